/*
 * outset.h: a set of output files written all-or-nothing.
 *
 * Requires: C11 and POSIX.1-2008 (open, linkat, rename, sigaction); nothing of eomgen.
 * Produces: for each target path, a temporary created exclusively in the target's folder
 *   (O_CREAT|O_EXCL|O_NOFOLLOW, mode 0644, named .NAME.XXXXXX.part), written by the caller
 *   through a FILE* or, for a program that writes to a path (gnuplot), through the temporary's
 *   path; outset_commit checks the whole set (every stream flushed and closed without error,
 *   every temporary a regular file, no target a directory) before the first rename, keeps the
 *   old targets under a backup name (a hard link, or a rename where links are refused), moves
 *   the new files in, and on any failure puts every old file back: the targets change all
 *   together or not at all.  A target that is a symbolic link is replaced, never followed.
 *   outset_abort removes the temporaries.
 * Breaks: while a set has live temporaries, SIGINT, SIGTERM and SIGHUP (where they are not
 *   ignored) are caught: the handler unlinks every live temporary and re-raises the signal with
 *   its default action.  Signals are blocked during a commit and delivered after it.
 *
 * Errors are never printed: each failing call returns -1 (or NULL) with the reason, strerror
 * included and the path escaped, in the caller's buffer given to outset_new.
 */
#ifndef OUTSET_H
#define OUTSET_H

#include <stddef.h>
#include <stdio.h>

typedef struct Outset Outset;

/* A new, empty set reporting into err (errsize bytes, kept by the caller for the set's life).
 * NULL when out of memory (err says so). */
Outset *outset_new(char *err, size_t errsize);

/* Add target path: creates its temporary and returns the entry's index, or -1.  An empty path,
 * a path ending in '/', '.' or '..', a directory and a target already in the set are refused. */
int outset_add(Outset *s, const char *path);

/* Add a target that is the caller's open descriptor fd (standard output, say), written through
 * like a device, and named name in messages; fd is duplicated, the caller keeps its own. */
int outset_add_fd(Outset *s, const char *name, int fd);

/* From now on a commit fails on a FIFO that has no reader instead of waiting for one (for a
 * run that already failed and writes what it has). */
void outset_nowait(Outset *s);

/* The entry's stream on its temporary (opened on first use), or NULL with err set.  Do not
 * fclose it: outset_commit and outset_abort do. */
FILE *outset_file(Outset *s, int i);

/* The entry's temporary path, for a writer that opens it by name; the entry's stream, if any,
 * is flushed and closed first.  NULL with err set when that fails. */
const char *outset_temp(Outset *s, int i);

/* The entry's target path as given. */
const char *outset_target(const Outset *s, int i);

/* Take entry i out of the set: its temporary is removed and its target left as it is. */
void outset_drop(Outset *s, int i);

/* Check the whole set, then replace every target or none.  0, or -1 with err set and every old
 * file in place; the temporaries are gone either way. */
int outset_commit(Outset *s);

/* Remove every temporary and keep every old file (idempotent). */
void outset_abort(Outset *s);

/* Abort what is not committed and free the set (NULL is fine). */
void outset_free(Outset *s);

/* path into buf (size n, always terminated) with bytes below 0x20, 0x7f and the backslash
 * written as \n, \t, \r, \\ or \xHH; truncated with "..." when it does not fit.  Returns buf. */
char *outset_escape(char *buf, size_t n, const char *path);

#endif
