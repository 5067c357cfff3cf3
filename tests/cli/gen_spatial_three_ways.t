# One orientation written three ways (one product of rotations, chained massless frames, rot() about the same axes) gives the same M and F: both methods' files are equal once the model's name is renamed
# run: for w in product chain axis; do $EOMGEN -o $W tests/models/ways_$w.model || exit 1; done
# then: for meth in lagrange tmt; do for w in chain axis; do for f in c h; do W_UP=$(echo $w | tr a-z A-Z); sed "s/ways_$w/ways_X/g; s/WAYS_$W_UP/WAYS_X/g" $W/ways_${w}_$meth.$f >$W/a && sed "s/ways_product/ways_X/g; s/WAYS_PRODUCT/WAYS_X/g" $W/ways_product_$meth.$f >$W/b && cmp -s $W/a $W/b || exit 1; done; done; done
# then: grep -q 'M\[8\]' $W/ways_axis_lagrange.c
