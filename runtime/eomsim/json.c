/*
 * json.c: eomsim's one JSON writer.
 *
 * Requires: json.h, C99 (isfinite).
 * Produces: json.h's functions.  Numbers are %.17g, which reads back to the same double, with
 *   -0 written as 0 and what is not finite as null; strings escape what JSON requires (the
 *   quote, the backslash, the control characters) and nothing else.
 * Breaks: nothing.
 */
#include "json.h"

#include <math.h>

void json_string(FILE *f, const char *s)
{
	fputc('"', f);
	for (; s && *s; s++) {
		unsigned char c = (unsigned char)*s;
		if (c == '"' || c == '\\')
			fprintf(f, "\\%c", c);
		else if (c < 0x20)
			fprintf(f, "\\u%04x", c);
		else
			fputc(c, f);
	}
	fputc('"', f);
}

void json_number(FILE *f, double v)
{
	if (isfinite(v))
		fprintf(f, "%.17g", v == 0 ? 0.0 : v);
	else
		fputs("null", f);
}

void json_int(FILE *f, long v)
{
	fprintf(f, "%ld", v);
}

void json_bool(FILE *f, int v)
{
	fputs(v ? "true" : "false", f);
}

void json_numbers(FILE *f, const double *v, int n)
{
	fputc('[', f);
	for (int i = 0; i < n; i++) {
		if (i)
			fputs(", ", f);
		json_number(f, v[i]);
	}
	fputc(']', f);
}

void json_open(JsonList *l, FILE *f, char bracket, const char *indent)
{
	l->f = f;
	l->count = 0;
	l->indent = indent ? indent : "";
	l->close = bracket == '{' ? '}' : ']';
	fputc(bracket, f);
}

void json_next(JsonList *l, int own_line)
{
	if (own_line)
		fprintf(l->f, "%s\n%s", l->count ? "," : "", l->indent);
	else if (l->count)
		fputs(", ", l->f);
	l->count++;
}

void json_key(JsonList *l, int own_line, const char *key)
{
	json_next(l, own_line);
	json_string(l->f, key);
	fputs(": ", l->f);
}

void json_close(JsonList *l)
{
	fputc(l->close, l->f);
}
