/*
 * opttab.h: a program's options as one table, from which its parser, its --help and the
 * OPTIONS section of its man page are all made.
 *
 * Requires: C99 and stdio; nothing of eomgen (eomsim uses it too).
 * Produces: opt_find, the entry an argument names; opt_help, the option lines of --help;
 *   opt_man, the OPTIONS section's body in troff (.TP items), which the Makefile splices into
 *   the man page's template.
 * Breaks: nothing; the table is the caller's, read only.
 */
#ifndef OPTTAB_H
#define OPTTAB_H

#include <stdio.h>

/* One option.  The table is an array indexed by the program's own enum of options, so that
 * its parser can switch on what opt_find returns. */
typedef struct {
	const char *name;       /* "--t-end" */
	const char *alias;      /* another name for it, shown first ("-h" of "--help"), or NULL */
	const char *arg;        /* what it takes, as --help shows it ("T", or the words it may
	                         * be: "cvode|rk4", lower case between '|'), or NULL */
	int value;              /* the parser takes the next argument as its value (an arg
	                         * alone may name operands: --registry MODEL...) */
	int joined;             /* shown on one line with the next entry, whose texts are both's */
	const char *help;       /* --help's text, its lines separated by '\n', or NULL if joined */
	const char *man;        /* the man page's paragraph: troff, every '-' that begins a word
	                         * (and every '-' after it in that word) written as '\-' by
	                         * opt_man; NULL if joined */
} OptSpec;

/* How --help lays the table out: each option's name and argument, padded to width with at
 * least gap spaces, then its text; the text's further lines indented to the same column. */
typedef struct {
	int width, gap;
} OptLayout;

/* The index of the entry whose name or alias is arg, or -1. */
int opt_find(const OptSpec *tab, int n, const char *arg);

/* Every entry, in order, as --help lines ("  --name ARG   text"). */
void opt_help(FILE *f, const OptSpec *tab, int n, OptLayout lay);

/* Every entry, in order, as a .TP item: the names in bold and their arguments in italic
 * (choices in roman), then the paragraph. */
void opt_man(FILE *f, const OptSpec *tab, int n);

#endif
