/*
 * gnuplot.c: gnuplot's strings and its pipe, for plot.c's pictures and the sweep's diagram
 * (gaitcmd.c).
 *
 * Requires: gnuplot.h, POSIX 2008 (popen, pclose).
 * Produces: gp_string, gp_run.
 * Breaks: nothing.
 */
#include "gnuplot.h"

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
