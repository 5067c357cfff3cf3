/*
 * csv.c: eomsim's one CSV writer.
 *
 * Requires: csv.h.
 * Produces: csv.h's functions: a comma before every field but a row's first, %.17g numbers,
 *   text quoted only where a comma, a quote or a line break needs it.
 * Breaks: nothing.
 */
#include "csv.h"

#include <string.h>

static void sep(CsvRow *r)
{
	if (r->fields++)
		fputc(',', r->f);
}

void csv_begin(CsvRow *r, FILE *f)
{
	r->f = f;
	r->fields = 0;
}

void csv_number(CsvRow *r, double v)
{
	sep(r);
	fprintf(r->f, "%.17g", v);
}

void csv_int(CsvRow *r, long v)
{
	sep(r);
	fprintf(r->f, "%ld", v);
}

static void text(FILE *f, const char *s, int quoted)
{
	for (; *s; s++) {
		if (quoted && *s == '"')
			fputc('"', f);
		fputc(*s, f);
	}
}

void csv_text2(CsvRow *r, const char *prefix, const char *suffix)
{
	sep(r);
	prefix = prefix ? prefix : "";
	suffix = suffix ? suffix : "";
	int quoted = strpbrk(prefix, ",\"\r\n") || strpbrk(suffix, ",\"\r\n");
	if (quoted)
		fputc('"', r->f);
	text(r->f, prefix, quoted);
	text(r->f, suffix, quoted);
	if (quoted)
		fputc('"', r->f);
}

void csv_text(CsvRow *r, const char *s)
{
	csv_text2(r, s, NULL);
}

void csv_empty(CsvRow *r)
{
	sep(r);
}

void csv_end(CsvRow *r)
{
	fputc('\n', r->f);
}
