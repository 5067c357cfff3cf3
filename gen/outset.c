/*
 * outset.c: a set of output files written all-or-nothing (see outset.h for the contract).
 *
 * Requires: POSIX.1-2008 (open with O_EXCL|O_NOFOLLOW|O_CLOEXEC, linkat, rename, lstat,
 *   sigaction, sigprocmask); C99 or later.  Nothing of eomgen or the runtime.
 * Produces: Outset and its calls; outset_escape for paths in messages.
 * Breaks: installs handlers for SIGINT, SIGTERM and SIGHUP (those not ignored) the first time a
 *   temporary is created; they unlink the live temporaries of every set and re-raise.
 *
 * A commit, with signals blocked throughout:
 *   1. check: every stream flushed and closed without error, every temporary still a regular
 *      file (lstat), no target a directory;
 *   2. keep: for every target that exists, a backup name .NAME.XXXXXX.old in its folder, made
 *      by linkat (the target stays in place) or, where links are refused, by rename onto a
 *      placeholder created exclusively;
 *   3. move: rename every temporary onto its target;
 *   4. on a failure in 2 or 3, every backup goes back onto its target (rename is atomic) and
 *      targets that did not exist are unlinked; on success the backups are unlinked.
 */
#include "outset.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

typedef struct Entry Entry;
struct Entry {
	char *target, *tmp, *backup;
	int fd;                     /* the temporary, until it has a stream or is closed */
	FILE *f;
	int had_old;                /* the target existed when the backup was made */
	int renamed_aside;          /* the backup was made by rename: the target is gone */
	int dropped;                /* taken out by outset_drop: not committed */
	volatile sig_atomic_t live; /* the temporary exists: the signal handler unlinks it */
	Entry *next_live;           /* every live entry of every set, for the handler */
};

struct Outset {
	char *err;
	size_t errsize;
	Entry **e;
	int n, cap;
	int done;                   /* committed or aborted */
};

#ifdef OUTSET_FAULTS
/* Test builds only: the entry whose rename onto its target fails, and no hard links. */
int outset_fault_rename = -1, outset_fault_nolink;
#define FAULT_RENAME(i) ((i) == outset_fault_rename ? (errno = EIO, 1) : 0)
#define FAULT_NOLINK() (outset_fault_nolink ? (errno = EPERM, 1) : 0)
#else
#define FAULT_RENAME(i) 0
#define FAULT_NOLINK() 0
#endif

/* The entries whose temporaries exist, for the signal handler.  Changed with signals blocked. */
static Entry *volatile live_list;
static int handlers_installed;
static const int caught[] = {SIGINT, SIGTERM, SIGHUP};
#define NCAUGHT (int)(sizeof caught / sizeof caught[0])

static void on_signal(int sig)
{
	for (Entry *e = live_list; e; e = e->next_live)
		if (e->live)
			unlink(e->tmp);
	signal(sig, SIG_DFL);
	raise(sig);
}

static void block(sigset_t *old)
{
	sigset_t all;
	sigemptyset(&all);
	for (int i = 0; i < NCAUGHT; i++)
		sigaddset(&all, caught[i]);
	sigprocmask(SIG_BLOCK, &all, old);
}

static void unblock(const sigset_t *old)
{
	sigprocmask(SIG_SETMASK, old, NULL);
}

static void install_handlers(void)
{
	if (handlers_installed)
		return;
	handlers_installed = 1;
	for (int i = 0; i < NCAUGHT; i++) {
		struct sigaction sa, old;
		if (sigaction(caught[i], NULL, &old) != 0 || old.sa_handler == SIG_IGN)
			continue;
		memset(&sa, 0, sizeof sa);
		sa.sa_handler = on_signal;
		sigfillset(&sa.sa_mask);
		sigaction(caught[i], &sa, NULL);
	}
}

static void live_remove(Entry *e)
{
	sigset_t old;
	block(&old);
	e->live = 0;
	for (Entry *volatile *p = &live_list; *p; p = &(*p)->next_live)
		if (*p == e) {
			*p = e->next_live;
			break;
		}
	unblock(&old);
}

/* One byte as it is printed: itself, or an escape. */
static const char *escaped(unsigned char c, char *buf)
{
	switch (c) {
	case '\n': return "\\n";
	case '\t': return "\\t";
	case '\r': return "\\r";
	case '\\': return "\\\\";
	}
	if (c < 0x20 || c == 0x7f)
		snprintf(buf, 8, "\\x%02x", c);
	else
		buf[0] = (char)c, buf[1] = 0;
	return buf;
}

char *outset_escape(char *buf, size_t n, const char *path)
{
	char c[8];
	size_t total = 0, k = 0;
	if (!n)
		return buf;
	for (const unsigned char *p = (const unsigned char *)path; *p; p++)
		total += strlen(escaped(*p, c));
	size_t room = total < n ? total : n > 4 ? n - 4 : 0;   /* what fits before "..." */
	for (const unsigned char *p = (const unsigned char *)path; *p; p++) {
		const char *e = escaped(*p, c);
		size_t len = strlen(e);
		if (k + len > room)
			break;
		memcpy(buf + k, e, len);
		k += len;
	}
	if (total >= n && n > 4)
		memcpy(buf + k, "...", 3), k += 3;
	buf[k] = 0;
	return buf;
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static int fail(Outset *s, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(s->err, s->errsize, fmt, ap);
	va_end(ap);
	return -1;
}

/* "'PATH'" escaped, in a buffer of the caller's. */
#define ESC(buf, path) outset_escape(buf, sizeof buf, path)

Outset *outset_new(char *err, size_t errsize)
{
	Outset *s = calloc(1, sizeof *s);
	if (!s) {
		if (errsize)
			snprintf(err, errsize, "out of memory for an output set");
		return NULL;
	}
	s->err = err;
	s->errsize = errsize;
	if (errsize)
		err[0] = 0;
	return s;
}

/* A name in the folder of target: DIR/.BASE.XXXXXX.SUFFIX with XXXXXX from a counter mixed with
 * the pid and the time; *fd the file created exclusively, or -1 with errno set. */
static char *unique(const char *target, const char *suffix, int *fd)
{
	static uint32_t counter;
	const char *slash = strrchr(target, '/');
	size_t dirlen = slash ? (size_t)(slash - target + 1) : 0;
	const char *base = target + dirlen;
	size_t n = strlen(target) + strlen(suffix) + 16;
	char *name = malloc(n);
	if (!name) {
		errno = ENOMEM;
		*fd = -1;
		return NULL;
	}
	static const char digits[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
	for (int attempt = 0; attempt < 100; attempt++) {
		uint32_t x = (uint32_t)getpid() * 2654435761u ^ (uint32_t)time(NULL) * 40503u ^
		             ++counter * 2246822519u;
		char r[7];
		for (int i = 0; i < 6; i++, x /= 62)
			r[i] = digits[x % 62];
		r[6] = 0;
		snprintf(name, n, "%.*s.%s.%s.%s", (int)dirlen, target, base, r, suffix);
		*fd = open(name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
		if (*fd >= 0 || errno != EEXIST)
			return name;
	}
	return name;    /* fd -1, errno EEXIST */
}

int outset_add(Outset *s, const char *path)
{
	char e1[512];
	if (s->done)
		return fail(s, "output set already committed or aborted");
	size_t len = strlen(path);
	const char *base = strrchr(path, '/');
	base = base ? base + 1 : path;
	if (!len)
		return fail(s, "an output file name is empty");
	if (!*base || !strcmp(base, ".") || !strcmp(base, ".."))
		return fail(s, "cannot write '%s': it names a directory", ESC(e1, path));
	for (int i = 0; i < s->n; i++)
		if (!s->e[i]->dropped && !strcmp(s->e[i]->target, path))
			return fail(s, "'%s' is written twice", ESC(e1, path));
	struct stat st;
	if (lstat(path, &st) == 0 && S_ISDIR(st.st_mode))
		return fail(s, "cannot write '%s': %s", ESC(e1, path), strerror(EISDIR));
	if (s->n == s->cap) {
		int cap = s->cap ? 2 * s->cap : 8;
		Entry **e = realloc(s->e, (size_t)cap * sizeof *e);
		if (!e)
			return fail(s, "out of memory for an output set");
		s->e = e;
		s->cap = cap;
	}
	Entry *e = calloc(1, sizeof *e);
	if (!e || !(e->target = strdup(path))) {
		free(e);
		return fail(s, "out of memory for an output set");
	}
	install_handlers();
	sigset_t old;
	block(&old);    /* the temporary is on the live list from its creation */
	e->tmp = unique(path, "part", &e->fd);
	int saved = errno;
	if (e->fd >= 0) {
		e->live = 1;
		e->next_live = live_list;
		live_list = e;
	}
	unblock(&old);
	if (e->fd < 0) {
		if (e->tmp)
			fail(s, "cannot write '%s': %s", ESC(e1, path), strerror(saved));
		else
			fail(s, "out of memory for an output set");
		free(e->tmp);
		free(e->target);
		free(e);
		return -1;
	}
	s->e[s->n] = e;
	return s->n++;
}

FILE *outset_file(Outset *s, int i)
{
	Entry *e = s->e[i];
	char e1[512];
	if (e->f)
		return e->f;
	if (e->fd < 0 || e->dropped) {
		fail(s, "'%s' is closed", ESC(e1, e->tmp));
		return NULL;
	}
	e->f = fdopen(e->fd, "w");
	if (!e->f) {
		fail(s, "cannot write '%s': %s", ESC(e1, e->tmp), strerror(errno));
		return NULL;
	}
	e->fd = -1;
	return e->f;
}

/* Flush and close the entry's stream or descriptor; 0 or -1 with err set. */
static int close_entry(Outset *s, Entry *e)
{
	char e1[512];
	int bad = 0, why = 0;
	if (e->f) {
		if (fflush(e->f) != 0)
			bad = 1, why = errno;
		if (ferror(e->f) && !bad)
			bad = 1, why = EIO;
		if (fclose(e->f) != 0 && !bad)
			bad = 1, why = errno;
		e->f = NULL;
	}
	if (e->fd >= 0) {
		if (close(e->fd) != 0 && !bad)
			bad = 1, why = errno;
		e->fd = -1;
	}
	if (bad)
		return fail(s, "cannot write '%s': %s", ESC(e1, e->target), strerror(why));
	return 0;
}

const char *outset_temp(Outset *s, int i)
{
	return close_entry(s, s->e[i]) ? NULL : s->e[i]->tmp;
}

const char *outset_target(const Outset *s, int i)
{
	return s->e[i]->target;
}

static void remove_temp(Entry *e)
{
	if (e->f)
		fclose(e->f);
	else if (e->fd >= 0)
		close(e->fd);
	e->f = NULL;
	e->fd = -1;
	if (e->live) {
		unlink(e->tmp);
		live_remove(e);
	}
}

void outset_drop(Outset *s, int i)
{
	remove_temp(s->e[i]);
	s->e[i]->dropped = 1;
}

void outset_abort(Outset *s)
{
	if (!s)
		return;
	for (int i = 0; i < s->n; i++)
		remove_temp(s->e[i]);
	s->done = 1;
}

/* A backup of e's existing target; 0, or -1 with err set (the target unchanged). */
static int keep_old(Outset *s, Entry *e)
{
	char e1[512];
	struct stat st;
	if (lstat(e->target, &st) != 0) {
		if (errno == ENOENT)
			return 0;
		return fail(s, "cannot write '%s': %s", ESC(e1, e->target), strerror(errno));
	}
	if (S_ISDIR(st.st_mode))
		return fail(s, "cannot write '%s': %s", ESC(e1, e->target), strerror(EISDIR));
	int fd;
	e->backup = unique(e->target, "old", &fd);
	if (fd < 0)
		return fail(s, "cannot keep the old '%s': %s", ESC(e1, e->target), strerror(errno));
	close(fd);
	/* a placeholder is ours: link needs it gone, rename replaces it */
	unlink(e->backup);
	if (!FAULT_NOLINK() && linkat(AT_FDCWD, e->target, AT_FDCWD, e->backup, 0) == 0) {
		e->had_old = 1;
		return 0;
	}
	int lerr = errno;
	if (lerr == EEXIST)
		return fail(s, "cannot keep the old '%s': %s", ESC(e1, e->target), strerror(lerr));
	/* no hard links here: move the old file aside; it comes back on a failure */
	if (rename(e->target, e->backup) != 0)
		return fail(s, "cannot keep the old '%s': %s", ESC(e1, e->target), strerror(errno));
	e->had_old = 1;
	e->renamed_aside = 1;
	return 0;
}

/* Put e's old target back (or remove a target that did not exist) after a failed commit;
 * moved: e's new file is in place. */
static void restore(Entry *e, int moved)
{
	if (e->had_old) {
		if (moved || e->renamed_aside)
			rename(e->backup, e->target);
		else
			unlink(e->backup);
	} else if (moved) {
		unlink(e->target);
	}
	e->had_old = 0;
}

int outset_commit(Outset *s)
{
	char e1[512];
	if (s->done)
		return fail(s, "output set already committed or aborted");
	sigset_t old;
	block(&old);
	int r = 0, kept = 0, moved = 0, n = 0;
	for (int i = 0; i < s->n; i++)    /* the dropped entries go to the end, out of the count */
		if (!s->e[i]->dropped) {
			Entry *e = s->e[i];
			s->e[i] = s->e[n];
			s->e[n++] = e;
		}
	int all = s->n;
	s->n = n;
	for (int i = 0; i < s->n && !r; i++)
		r = close_entry(s, s->e[i]);
	for (int i = 0; i < s->n && !r; i++) {
		Entry *e = s->e[i];
		struct stat st;
		if (lstat(e->tmp, &st) != 0 || !S_ISREG(st.st_mode))
			r = fail(s, "cannot write '%s': its temporary is gone or replaced",
			         ESC(e1, e->target));
		else if (lstat(e->target, &st) == 0 && S_ISDIR(st.st_mode))
			r = fail(s, "cannot write '%s': %s", ESC(e1, e->target), strerror(EISDIR));
	}
	while (!r && kept < s->n && !(r = keep_old(s, s->e[kept])))
		kept++;
	while (!r && moved < s->n) {
		Entry *e = s->e[moved];
		if (FAULT_RENAME(moved) || rename(e->tmp, e->target) != 0)
			r = fail(s, "cannot write '%s': %s", ESC(e1, e->target), strerror(errno));
		else
			e->live = 0, moved++;
	}
	if (r) {
		/* entries below kept have their backups (or had no old file), below moved their new
		 * file in place; a failed keep_old left its entry as it was */
		for (int i = 0; i < kept; i++)
			restore(s->e[i], i < moved);
	} else {
		for (int i = 0; i < s->n; i++)
			if (s->e[i]->had_old)
				unlink(s->e[i]->backup);
	}
	for (int i = 0; i < s->n; i++) {
		Entry *e = s->e[i];
		if (e->live)
			unlink(e->tmp);
		live_remove(e);
	}
	s->n = all;
	s->done = 1;
	unblock(&old);
	return r;
}

void outset_free(Outset *s)
{
	if (!s)
		return;
	if (!s->done)
		outset_abort(s);
	for (int i = 0; i < s->n; i++) {
		free(s->e[i]->target);
		free(s->e[i]->tmp);
		free(s->e[i]->backup);
		free(s->e[i]);
	}
	free(s->e);
	free(s);
}
