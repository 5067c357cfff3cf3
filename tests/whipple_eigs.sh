# whipple_eigs.sh MODEL_ARGS...: eomsim's --linearize eigenvalues as one line "re1 im1 ... " of
# the text's "eigenvalues of A:" block (lines "  re" or "  re +- imi"), in the order printed.
# Requires: $EOMSIM.  Produces: the line on stdout.  Breaks: nothing.
$EOMSIM "$@" | awk '/^eigenvalues of A:/ { on = 1; next } on && /^  / { re = $1; im = 0; if (NF == 3) { im = $3; sub(/i$/, "", im); if ($2 == "-") im = -im } printf "%s%.17g %.17g", n++ ? " " : "", re, im; next } on { on = 0 } END { printf "\n" }'
