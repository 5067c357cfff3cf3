/*
 * json.h: eomsim's one JSON writer (json.c), for --linearize, --gait and --sweep.
 *
 * Requires: C99, stdio.
 * Produces: JSON text on a FILE of the caller's: strings escaped (a quote and a backslash
 *   escaped by a backslash, every control character as \u00XX; other bytes as they are, so
 *   that UTF-8 passes), numbers exact (%.17g, -0 as 0) and null for a number that is not
 *   finite (JSON has no NaN or infinity), booleans, arrays of numbers, and objects and arrays
 *   written member by member (JsonList), each member either after ", " on the same line or
 *   on a line of its own after an indent.
 * Breaks: nothing; write errors are the FILE's (ferror), checked by the caller when it closes.
 */
#ifndef JSON_H
#define JSON_H

#include <stdio.h>

void json_string(FILE *f, const char *s);       /* s NULL: "" */
void json_number(FILE *f, double v);
void json_int(FILE *f, long v);
void json_bool(FILE *f, int v);
/* [v0, v1, ...]: n numbers (n 0: []). */
void json_numbers(FILE *f, const double *v, int n);

/* An object or an array being written: its members (elements) so far. */
typedef struct {
	FILE *f;
	int count;
	const char *indent;     /* before a member on a line of its own */
	char close;             /* '}' or ']' */
} JsonList;

/* '{' (object) or '[' (array) on f; a member on a line of its own gets indent before it. */
void json_open(JsonList *l, FILE *f, char bracket, const char *indent);
/* Before an element: ", " after the first, or with own_line "," (after the first), a newline
 * and the indent. */
void json_next(JsonList *l, int own_line);
/* Before an object's member: json_next, then "key": . */
void json_key(JsonList *l, int own_line, const char *key);
/* '}' for an object opened with '{', ']' for an array. */
void json_close(JsonList *l);

#endif
