/*
 * number_test.c: gen/number.c on its own (it links nothing else).
 *
 * Prints "ok NAME" / "not ok NAME" per case and exits 1 when any failed.  The expected values
 * are written by hand from the grammar in gen/number.h.
 */
#include "../gen/number.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static int failed;

static void report(int ok, const char *what, const char *text)
{
	printf("%s number %s '%s'\n", ok ? "ok" : "not ok", what, text);
	if (!ok)
		failed = 1;
}

/* text must parse to num/den exactly and to the double value. */
static void exact(const char *text, int flags, long long num, long long den, double value)
{
	Number n;
	const char *why = NULL;
	int ok = number_parse(text, strlen(text), flags, &n, &why) == NUMBER_OK && n.exact &&
	         n.num == num && n.den == den && n.value == value;
	report(ok, "exact", text);
}

/* text is a number whose value does not fit a 64-bit rational. */
static void inexact(const char *text, double value)
{
	Number n;
	int ok = number_parse(text, strlen(text), NUMBER_SIGN, &n, NULL) == NUMBER_OK && !n.exact &&
	         (isinf(value) ? isinf(n.value) : fabs(n.value - value) <= 1e-15 * fabs(value));
	report(ok, "inexact", text);
}

/* text is refused, with this reason. */
static void refused(const char *text, int flags, const char *reason)
{
	Number n;
	const char *why = NULL;
	int ok = number_parse(text, strlen(text), flags, &n, &why) == NUMBER_MALFORMED && why &&
	         !strcmp(why, reason);
	report(ok, "refuses", text);
}

int main(void)
{
	exact("2", 0, 2, 1, 2.0);
	exact("0.5", 0, 1, 2, 0.5);
	exact(".25", 0, 1, 4, 0.25);
	exact("3.", 0, 3, 1, 3.0);
	exact("1e1", 0, 10, 1, 10.0);
	exact("1.5E+2", 0, 150, 1, 150.0);
	exact("2.50e-1", 0, 1, 4, 0.25);
	exact("1.000e-18", 0, 1, 1000000000000000000, 1e-18);
	exact("0e40", 0, 0, 1, 0.0);
	exact("+2", NUMBER_SIGN, 2, 1, 2.0);
	exact("-0.75", NUMBER_SIGN, -3, 4, -0.75);
	exact("9223372036854775807", 0, 9223372036854775807, 1, 9223372036854775807.0);
	inexact("9223372036854775808", 9223372036854775808.0);
	inexact("1e-19", 1e-19);
	inexact("1e41", 1e41);
	inexact("-1e400", -INFINITY);
	refused("", NUMBER_SIGN, "an empty text");
	refused("+2", 0, "a sign, which is an operator here");
	refused("--1", NUMBER_SIGN, "no digits");
	refused("+-1", NUMBER_SIGN, "no digits");
	refused(".", NUMBER_SIGN, "no digits");
	refused("-", NUMBER_SIGN, "no digits");
	refused("e5", NUMBER_SIGN, "no digits");
	refused("1e1-", NUMBER_SIGN, "characters after the number");
	refused("1.5.5", NUMBER_SIGN, "a second decimal point");
	refused("1e", NUMBER_SIGN, "an exponent without digits");
	refused("1e+", NUMBER_SIGN, "an exponent without digits");
	refused("2a", NUMBER_SIGN, "characters after the number");
	refused("1 ", NUMBER_SIGN, "characters after the number");
	refused(" 1", NUMBER_SIGN, "no digits");
	refused("inf", NUMBER_SIGN, "no digits");
	refused("nan", NUMBER_SIGN, "no digits");
	refused("0x10", NUMBER_SIGN, "characters after the number");
	/* The length bounds the text: what follows is not read. */
	Number n;
	int ok = number_parse("12345", 2, 0, &n, NULL) == NUMBER_OK && n.num == 12 && n.value == 12.0;
	report(ok, "prefix", "12|345");
	return failed;
}
