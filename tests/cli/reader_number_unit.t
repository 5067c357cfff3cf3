# gen/number.c alone, compiled by the case itself: exact values, doubles and refusals
# run: $CC -std=c99 -Wall -Wextra -Wconversion -Werror tests/number_test.c gen/number.c -lm -o $W/number_test && $W/number_test
# no-stderr: error
# stdout: ok number prefix
