/*
 * gnuplot.c: gnuplot's strings and its pipe, for plot.c's pictures, the sweep's diagram (gaitcmd.c)
 * and the eigenvalues along a sweep (linreport.c).
 *
 * Requires: gnuplot.h, POSIX 2008 (popen, pclose).
 * Produces: gp_string, gp_run, gp_run_stream.
 * Breaks: nothing.
 */
#include "gnuplot.h"

#include <stdlib.h>

void gp_string(FILE *g, const char *s)
{
	fputc('\'', g);
	for (; *s; s++) {
		if (*s == '\'')
			fputc('\'', g);
		fputc(*s, g);
	}
	fputc('\'', g);
}

int gp_run(const char *command, const char *script, size_t len)
{
	FILE *g = popen(command, "w");
	if (!g)
		return -1;
	fwrite(script, 1, len, g);
	return pclose(g) != 0 ? -2 : 0;
}

int gp_run_stream(FILE *g, char **text, size_t *len, const char *what, char *err,
                  size_t errsize)
{
	if (fclose(g)) {
		free(*text);
		*text = NULL;
		snprintf(err, errsize, "out of memory");
		return -1;
	}
	int r = gp_run("gnuplot", *text, *len);
	free(*text);
	*text = NULL;
	if (r == -1)
		snprintf(err, errsize, "cannot run gnuplot");
	else if (r)
		snprintf(err, errsize, "gnuplot failed on %s", what);
	return r ? -1 : 0;
}
