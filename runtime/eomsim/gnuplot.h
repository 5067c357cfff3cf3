/*
 * gnuplot.h: what eomsim's pictures share of gnuplot (gnuplot.c): its strings and its pipe.
 *
 * Requires: C99, stdio; POSIX popen for gp_run.
 * Produces: gp_string, the one quoting of a path or a title for a gnuplot script (in single
 *   quotes, a quote doubled: nothing else is special there; a path with a control character
 *   must have been refused before), and gp_run, a script handed to gnuplot on its stdin (from
 *   a memory stream: gp_run_stream).
 * Breaks: nothing.
 */
#ifndef GNUPLOT_H
#define GNUPLOT_H

#include <stddef.h>
#include <stdio.h>

void gp_string(FILE *g, const char *s);

/* The len bytes of script on the stdin of the shell command (plain "gnuplot", or a command
 * that runs it with its output redirected).  0; -1 when the command cannot be started (errno
 * says why); -2 when it ends with a status other than 0. */
int gp_run(const char *command, const char *script, size_t len);

/* The script written to g, a stream of open_memstream(text, len): closed, handed to plain
 * gnuplot and freed.  0, or -1 with err saying why (what names the picture: "the eigenvalue
 * plot"). */
int gp_run_stream(FILE *g, char **text, size_t *len, const char *what, char *err,
                  size_t errsize);

#endif
