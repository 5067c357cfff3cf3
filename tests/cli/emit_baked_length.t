# NAME_BAKED is one string literal: past C99's 4095 characters (-Woverlength-strings) the model
# is refused with the limit named, and nothing is written; 157 baked parameters (4081 characters)
# compile strictly where the macro is used
# run: { echo "model many"; echo "coordinates q"; echo "parameters $(seq -f 'parameter_number_%03g' -s ' ' 1 400)"; printf 'body b mass 1\n  x = q\n  y = 0\n'; } >$W/many.model && mkdir -p $W/out && $EOMGEN $W/many.model --bake "$(seq -f 'parameter_number_%03g=0.25' -s , 1 400)" -o $W/out
# status: 1
# stderr-first: eomgen: error: the list of baked parameters in MANY_BAKED is 10399 characters long and exceeds the limit of 4095 characters of a C99 string literal (EMIT_MAX_BAKED)
# then: [ -z "$(ls -A $W/out)" ]
# then: $EOMGEN $W/many.model --bake "$(seq -f 'parameter_number_%03g=0.25' -s , 1 157)" -o $W/out 2>/dev/null && printf '#include "many_lagrange.h"\nconst char *baked(void);\nconst char *baked(void) { return MANY_BAKED; }\n' >$W/use.c && for cc in gcc clang; do ! command -v $cc >/dev/null || $cc -std=c99 -Wall -Wextra -Wpedantic -Werror -I$W/out -c $W/use.c -o $W/use.o || exit 1; done
# then: ! $EOMGEN $W/many.model --bake "$(seq -f 'parameter_number_%03g=0.25' -s , 1 158)" -o $W/out 2>/dev/null
