/*
 * csv.h: eomsim's one CSV writer (csv.c), for the run's table and the sweep's tables.
 *
 * Requires: C99, stdio.
 * Produces: rows of fields separated by commas, each row ended by a newline: numbers as %.17g
 *   (exact: read back, the same double; -0, inf and nan as printf writes them), integers,
 *   text (a field with a comma, a quote or a line break in double quotes, its quotes doubled,
 *   as RFC 4180 has it; the names of models, which are identifiers, never need them) and
 *   empty fields.
 * Breaks: nothing; write errors are the FILE's (ferror), checked by the caller when it closes.
 */
#ifndef CSV_H
#define CSV_H

#include <stdio.h>

/* A row being written: its fields so far. */
typedef struct {
	FILE *f;
	int fields;
} CsvRow;

void csv_begin(CsvRow *r, FILE *f);
void csv_number(CsvRow *r, double v);
void csv_int(CsvRow *r, long v);
void csv_text(CsvRow *r, const char *s);        /* s NULL: an empty field */
/* The text of prefix and suffix together, as one field (a column named from two parts). */
void csv_text2(CsvRow *r, const char *prefix, const char *suffix);
void csv_empty(CsvRow *r);
void csv_end(CsvRow *r);

#endif
