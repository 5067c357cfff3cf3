# make install and uninstall with a DESTDIR that has a space write under it and nowhere else (an
# unquoted path once installed into ./dir/usr/bin of the tree); a DESTDIR with a quote is refused
# before anything is written.
# run: make -s install B=$B DESTDIR="$(realpath $W)/inst dir" PREFIX=/usr >$W/make.log && [ -x "$W/inst dir/usr/bin/eomsim" ] && [ ! -e dir ] && [ ! -e "$W/inst" ] && echo installed && make -s uninstall B=$B DESTDIR="$(realpath $W)/inst dir" PREFIX=/usr && echo "left: $(find "$W/inst dir" -type f | wc -l)" && ! make -s install B=$B DESTDIR="$(realpath $W)/it's" PREFIX=/usr 2>$W/quote.err && [ ! -e "$W/it's" ] && [ ! -e "$W/it" ] && cat $W/quote.err
# stdout: installed
# stdout: left: 0
# stdout: make: DESTDIR and PREFIX may not contain a quote
