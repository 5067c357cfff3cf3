/*
 * outset.h: a set of output files written all-or-nothing.
 *
 * Requires: C11 and POSIX.1-2008 (open, linkat, rename, fsync, sigaction, AF_UNIX sockets);
 *   nothing of eomgen.
 * Produces: for each target path, a temporary created exclusively (O_CREAT|O_EXCL|O_NOFOLLOW,
 *   mode 0644, named .NAME.XXXXXX.part) in the target's folder, written by the caller through a
 *   FILE* or, for a program that writes to a path (gnuplot), through the temporary's path.
 *   outset_commit checks the whole set (every stream flushed and closed without error, every
 *   temporary a regular file, no target a directory or a block device), fsyncs every new file,
 *   then writes the through targets (below), then keeps the old regular targets under a backup
 *   name (a hard link, or a rename where links are refused), moves the new files in and fsyncs
 *   their folders (as git and SQLite do: file, rename, folder), and on any failure of those
 *   steps puts every old file back: the regular targets change all together or not at all.  A
 *   target that is a symbolic link is replaced, never followed, unless it is the user's or
 *   root's and leads to a device, FIFO or socket (/dev/stdout).
 *   A target that exists and is not a regular file (a character device, a FIFO, a socket, or a
 *   descriptor given by outset_add_fd) is written through: its temporary is made in $TMPDIR
 *   (default /tmp), and at the commit, after the checks and before any rename, the target is
 *   opened for writing (O_WRONLY, no O_TRUNC; a socket is connected), never renamed over or
 *   unlinked, and the temporary's bytes are copied into it.  Opening a FIFO waits for its reader
 *   (as `cat > fifo` does; signals are not blocked then) unless outset_nowait was called; a set
 *   that is aborted or fails its checks never opens one.  A through write that fails (ENOSPC
 *   on /dev/full, EPIPE on a closed pipe: SIGPIPE is ignored while writing) fails the commit
 *   before any regular target changes; what went through cannot be taken back.
 *   outset_abort removes the temporaries.
 * Breaks: while a set has live temporaries, SIGINT, SIGTERM and SIGHUP (where they are not
 *   ignored) are caught: the handler unlinks every live temporary and re-raises the signal with
 *   its default action.  Signals are blocked during a commit and delivered after it.
 *
 * Errors are never printed: each failing call returns -1 (or NULL) with the target's path
 * (escaped) and the reason (strerror; the reason of a stream's earlier failed write, which stdio
 * does not keep, is found again by one more write), in the caller's buffer given to outset_new.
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
 * a path ending in '/', '.' or '..', a directory, a block device and a target already in the set
 * are refused; a device, FIFO or socket is written through, and /dev/stdout, /dev/stderr,
 * /dev/fd/N and /proc/self/fd/N through that descriptor (as outset_add_fd). */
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

/* Check the whole set, then write every through target and replace every regular target or
 * none.  0, or -1 with err set and every old regular file in place; the temporaries are gone
 * either way. */
int outset_commit(Outset *s);

/* Remove every temporary and keep every old file (idempotent). */
void outset_abort(Outset *s);

/* Abort what is not committed and free the set (NULL is fine). */
void outset_free(Outset *s);

/* path into buf (size n, always terminated) with bytes below 0x20, 0x7f and the backslash
 * written as \n, \t, \r, \\ or \xHH; truncated with "..." when it does not fit.  Returns buf. */
char *outset_escape(char *buf, size_t n, const char *path);

#endif
