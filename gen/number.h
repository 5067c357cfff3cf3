/*
 * number.h: one parser for decimal numbers, shared by the model reader, eomgen's --bake and
 * eomsim's --set and --q0, so that all of them accept and refuse the same texts.
 *
 * Requires: C99, <stddef.h> and <stdint.h> only: eomsim links number.c as it is.  Produces: an
 * exact rational and the nearest double for an accepted text, a reason for a refused one.
 */
#ifndef NUMBER_H
#define NUMBER_H

#include <stddef.h>
#include <stdint.h>

/* number = [sign] mantissa [exponent]          no spaces anywhere
 * sign     = "+" | "-"                         only with NUMBER_SIGN (option values); in the model
 *                                              language a sign is an operator, not part of a number
 * mantissa = DIGITS [ "." [DIGITS] ] | "." DIGITS
 * exponent = ("e" | "E") [ "+" | "-" ] DIGITS
 * Nothing else: no "inf", "nan", hexadecimal, "1.2.3", "1e", "+-1" or trailing characters. */
#define NUMBER_SIGN 1

/* Exponents above this (of either sign) do not fit an exact rational anyway (10^19 > 2^63); it
 * also bounds the work on a text like 1e999999999. */
#define NUMBER_MAX_EXP 40

typedef struct {
	int64_t num, den;   /* the exact value num/den when exact: den > 0, gcd(num, den) == 1 */
	int exact;          /* 1 when the value fits a 64-bit rational */
	double value;       /* the nearest double (inf past DBL_MAX; the caller checks) */
} Number;

typedef enum {
	NUMBER_OK,
	NUMBER_MALFORMED,   /* not a number at all: *why says what is wrong */
} NumberStatus;

/* Parse s[0..len) as a whole.  On NUMBER_OK *out holds the value (out->exact says whether the
 * rational is valid; a model number must be exact, an option value need not); otherwise *why
 * (when why is not NULL) is a short reason such as "a second decimal point". */
NumberStatus number_parse(const char *s, size_t len, int flags, Number *out, const char **why);

#endif
