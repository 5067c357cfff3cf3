/*
 * number.c: decimal numbers as the model language writes them (see number.h for the grammar).
 *
 * Requires: nothing but the C library.  Produces: for a text, either a reason to refuse it or
 * its exact value as a 64-bit rational (when it fits) and its nearest double.  The rational is
 * the one rat_from_decimal gave before this file existed: the mantissa's trailing zeros are
 * dropped against a negative exponent, then the mantissa is scaled by 10^exponent or the
 * denominator is, with every step checked for overflow.
 */
#include "number.h"

#include <stdlib.h>
#include <string.h>

static int is_digit(char c)
{
	return c >= '0' && c <= '9';
}

static int64_t gcd(int64_t a, int64_t b)
{
	if (a < 0)
		a = -a;
	while (b) {
		int64_t t = a % b;
		a = b;
		b = t;
	}
	return a;
}

static NumberStatus refuse(const char **why, const char *reason)
{
	if (why)
		*why = reason;
	return NUMBER_MALFORMED;
}

/* The exact rational of a checked text: 0 when it does not fit. */
static int exact(const char *s, size_t len, int64_t *num_out, int64_t *den_out)
{
	int64_t num = 0, den = 1;
	long exp = 0;
	size_t i = 0;
	int neg = 0, frac = 0;
	if (s[i] == '+' || s[i] == '-')
		neg = s[i++] == '-';
	for (; i < len && (s[i] == '.' || is_digit(s[i])); i++) {
		if (s[i] == '.') {
			frac = 1;
			continue;
		}
		if (__builtin_mul_overflow(num, 10, &num) || __builtin_add_overflow(num, s[i] - '0', &num))
			return 0;
		if (frac)
			exp--;
	}
	if (i < len) {
		int eneg = 0;
		long e = 0;
		i++;
		if (s[i] == '+' || s[i] == '-')
			eneg = s[i++] == '-';
		for (; i < len; i++) {
			e = e * 10 + (s[i] - '0');
			if (e > NUMBER_MAX_EXP)
				return 0;
		}
		exp += eneg ? -e : e;
	}
	/* Trailing zeros of the mantissa go first, so that 1.000e-20 does not overflow needlessly. */
	while (exp < 0 && num % 10 == 0 && num != 0) {
		num /= 10;
		exp++;
	}
	if (num == 0)
		exp = 0;
	for (; exp > 0; exp--)
		if (__builtin_mul_overflow(num, 10, &num))
			return 0;
	for (; exp < 0; exp++)
		if (__builtin_mul_overflow(den, 10, &den))
			return 0;
	int64_t g = gcd(num, den);
	*num_out = (neg ? -num : num) / g;
	*den_out = den / g;
	return 1;
}

NumberStatus number_parse(const char *s, size_t len, int flags, Number *out, const char **why)
{
	size_t i = 0, digits = 0;
	if (len == 0)
		return refuse(why, "an empty text");
	if (s[0] == '+' || s[0] == '-') {
		if (!(flags & NUMBER_SIGN))
			return refuse(why, "a sign, which is an operator here");
		i++;
	}
	for (; i < len && is_digit(s[i]); i++)
		digits++;
	if (i < len && s[i] == '.')
		for (i++; i < len && is_digit(s[i]); i++)
			digits++;
	if (!digits)
		return refuse(why, "no digits");
	if (i < len && (s[i] == 'e' || s[i] == 'E')) {
		i++;
		if (i < len && (s[i] == '+' || s[i] == '-'))
			i++;
		if (i == len || !is_digit(s[i]))
			return refuse(why, "an exponent without digits");
		while (i < len && is_digit(s[i]))
			i++;
	}
	if (i < len)
		return refuse(why, s[i] == '.' ? "a second decimal point" : "characters after the number");

	Number n = {0, 1, 0, 0.0};
	n.exact = exact(s, len, &n.num, &n.den);
	/* strtod needs a terminated copy: s may go on with characters that would extend the number. */
	char small[64], *copy = len < sizeof small ? small : malloc(len + 1);
	if (!copy)
		return refuse(why, "a text too long to convert");
	memcpy(copy, s, len);
	copy[len] = 0;
	n.value = strtod(copy, NULL);
	if (copy != small)
		free(copy);
	*out = n;
	return NUMBER_OK;
}
