/*
 * opttab.c: a program's options as one table (opttab.h): the parser's look-up, --help's
 * lines and the man page's OPTIONS items, all from the same entries.
 *
 * Requires: opttab.h.  Produces: text on the caller's stream, nothing else.
 * Breaks: nothing.
 *
 * The man page's text is troff as the table writes it, with one change: a word that begins
 * with '-' (an option, a negative number) has each of its '-' written as '\-', troff's minus,
 * which the terminal shows as the '-' a user types; a hyphen inside a word ("step-to-step",
 * "1e-10") stays a hyphen, as the man pages have always written them.
 */
#include "opttab.h"

#include <string.h>

/* The column past which opt_man starts a new output line (troff fills the text anyway). */
#define MAN_COLUMNS 92

int opt_find(const OptSpec *tab, int n, const char *arg)
{
	for (int k = 0; k < n; k++)
		if (!strcmp(arg, tab[k].name) || (tab[k].alias && !strcmp(arg, tab[k].alias)))
			return k;
	return -1;
}

/* The entries tab[k..end) shown together: k and those joined to it. */
static int group_end(const OptSpec *tab, int n, int k)
{
	while (k < n - 1 && tab[k].joined)
		k++;
	return k + 1;
}

static void help_head(FILE *f, const OptSpec *tab, int k, int end, OptLayout lay)
{
	int len = 0;
	for (int j = k; j < end; j++) {
		const OptSpec *o = &tab[j];
		len += fprintf(f, "%s%s%s%s%s%s", j > k ? "  " : "", o->alias ? o->alias : "",
		               o->alias ? ", " : "", o->name, o->arg ? " " : "", o->arg ? o->arg : "");
	}
	fprintf(f, "%*s", len + lay.gap > lay.width ? lay.gap : lay.width - len, "");
}

void opt_help(FILE *f, const OptSpec *tab, int n, OptLayout lay)
{
	for (int k = 0; k < n; k = group_end(tab, n, k)) {
		int end = group_end(tab, n, k);
		fputs("  ", f);
		help_head(f, tab, k, end, lay);
		for (const char *s = tab[end - 1].help; *s; s++) {
			fputc(*s, f);
			if (*s == '\n')
				fprintf(f, "%*s", 2 + lay.width, "");
		}
		fputc('\n', f);
	}
}

/* One word of man text (n bytes of w, no blanks), escaped; f NULL: only its length. */
static size_t man_word(FILE *f, const char *w, size_t n)
{
	size_t len = 0;
	int start = 1, dashed = 0;
	for (size_t i = 0; i < n; i++) {
		char c = w[i];
		if (c == '\\' && i + 1 < n) {
			/* an escape passes as it is; after a font change a word begins again */
			size_t m = w[i + 1] == 'f' && i + 2 < n ? 3 : 2;
			if (f)
				fwrite(w + i, 1, m, f);
			len += m;
			start = m == 3;
			i += m - 1;
			continue;
		}
		if (c == '-' && (start || dashed)) {
			dashed = 1;
			if (f)
				fputs("\\-", f);
			len += 2;
		} else {
			if (f)
				fputc(c, f);
			len++;
			if (!(c >= 'a' && c <= 'z') && !(c >= 'A' && c <= 'Z') && !(c >= '0' && c <= '9'))
				dashed = 0;
		}
		start = c == '(' || c == '[' || c == '"' || c == '\'' || c == '`' || c == '=';
	}
	return len;
}

/* A paragraph of man text, filled to MAN_COLUMNS; a line never begins with a control
 * character ('.' or '\''). */
static void man_paragraph(FILE *f, const char *s)
{
	size_t col = 0;
	while (*s) {
		if (*s == ' ' || *s == '\n') {
			s++;
			continue;
		}
		size_t n = strcspn(s, " \n");
		size_t len = man_word(NULL, s, n);
		if (col && col + 1 + len > MAN_COLUMNS) {
			fputc('\n', f);
			col = 0;
		} else if (col) {
			fputc(' ', f);
			col++;
		}
		if (!col && (*s == '.' || *s == '\''))
			col += (size_t)fprintf(f, "\\&");
		col += man_word(f, s, n);
		s += n;
	}
	fputc('\n', f);
}

/* man_word of a whole string (a name or an argument: no blanks, or blanks kept). */
static void man_string(FILE *f, const char *s)
{
	man_word(f, s, strlen(s));
}

/* An argument that lists the words it may be ("cvode|rk4"), not one to stand for a value
 * ("NAME=EXPR|FILE.csv"). */
static int choices(const char *arg)
{
	return strchr(arg, '|') && strspn(arg, "abcdefghijklmnopqrstuvwxyz0123456789|") == strlen(arg);
}

/* The item's head: .B for one name alone; else .BI (.BR when every argument is a choice)
 * alternating the names in bold with what follows each: its argument in italic (in roman for
 * choices), then ", " in roman before the next name. */
static void man_head(FILE *f, const OptSpec *tab, int k, int end)
{
	const char *names[8], *args[8];
	int nn = 0, italic = 0;
	for (int j = k; j < end; j++) {
		const OptSpec *o = &tab[j];
		if (o->alias && nn < 8) {
			args[nn] = NULL;
			names[nn++] = o->alias;
		}
		if (nn < 8) {
			args[nn] = o->arg;
			names[nn++] = o->name;
		}
		italic |= o->arg && !choices(o->arg);
	}
	if (nn == 1 && !args[0]) {
		fputs(".B ", f);
		man_string(f, names[0]);
		fputc('\n', f);
		return;
	}
	fputs(italic ? ".BI" : ".BR", f);
	for (int j = 0; j < nn; j++) {
		fputc(' ', f);
		man_string(f, names[j]);
		if (!args[j] && j == nn - 1)
			break;
		fputs(" \"", f);
		if (args[j]) {
			fputc(' ', f);
			man_string(f, args[j]);
		}
		if (j < nn - 1)
			fputs(italic ? "\\fR, " : ", ", f);
		fputc('"', f);
	}
	fputc('\n', f);
}

void opt_man(FILE *f, const OptSpec *tab, int n)
{
	for (int k = 0; k < n; k = group_end(tab, n, k)) {
		int end = group_end(tab, n, k);
		fputs(".TP\n", f);
		man_head(f, tab, k, end);
		man_paragraph(f, tab[end - 1].man);
	}
}
