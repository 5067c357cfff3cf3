/*
 * outset.c: a set of output files written all-or-nothing (see outset.h for the contract).
 *
 * Requires: POSIX.1-2008 (open with O_EXCL|O_NOFOLLOW|O_CLOEXEC, linkat, rename, lstat, fsync,
 *   sigaction, sigprocmask, AF_UNIX sockets); C99 or later.  Nothing of eomgen or the runtime.
 * Produces: Outset and its calls; outset_escape for paths in messages.
 * Breaks: installs handlers for SIGINT, SIGTERM and SIGHUP (those not ignored) the first time a
 *   temporary is created; they unlink the live temporaries of every set and re-raise.  SIGPIPE
 *   is ignored while a commit writes through, and restored after.
 *
 * A commit:
 *   1. check, signals free: every stream flushed and closed without error, every temporary still
 *      a regular file (lstat), every target classified again (a directory or block device is
 *      refused; a target that became a FIFO is written through; one that stopped being one
 *      fails);
 *   2. fsync every temporary of a regular target;
 *   3. open every through target (a FIFO waits for a reader here, interruptible) and copy its
 *      temporary into it;
 *   then, with signals blocked:
 *   4. keep: for every regular target that exists, a backup name .NAME.XXXXXX.old in its folder,
 *      made by linkat (the target stays in place) or, where links are refused, by rename onto a
 *      placeholder created exclusively;
 *   5. move: rename every temporary onto its regular target, then fsync each folder once;
 *   6. on a failure in 4 or 5, every backup goes back onto its target (rename is atomic) and
 *      targets that did not exist are unlinked; on success the backups are unlinked.  A through
 *      target is never renamed, restored or unlinked.
 */
#include "outset.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

typedef struct Entry Entry;
struct Entry {
	char *target, *tmp, *backup;
	int fd;                     /* the temporary, until it has a stream or is closed */
	int through;                /* the target is not a regular file: written through, not renamed */
	int tfd;                    /* a through target's descriptor once opened (or given), or -1 */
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
	int nowait;                 /* outset_nowait: a FIFO without a reader fails, never waits */
};

#ifdef OUTSET_FAULTS
/* Test builds only: the entry whose rename onto its target fails, no hard links, a stream whose
 * writes fail with ENOSPC from the first byte (its entry's index), and a hook told of every
 * fsync and rename ("fsync", "rename", "fsync-folder" and the path) in the order they happen. */
int outset_fault_rename = -1, outset_fault_nolink, outset_fault_write = -1;
void (*outset_trace)(const char *what, const char *path);
#define FAULT_RENAME(i) ((i) == outset_fault_rename ? (errno = EIO, 1) : 0)
#define FAULT_NOLINK() (outset_fault_nolink ? (errno = EPERM, 1) : 0)
#define TRACE(what, path) (outset_trace ? outset_trace(what, path) : (void)0)
#else
#define FAULT_RENAME(i) 0
#define FAULT_NOLINK() 0
#define TRACE(what, path) ((void)0)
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

/* The folder of the temporaries of through targets: $TMPDIR when it is set, else /tmp (a
 * device's folder, /dev, is no place for them). */
static const char *scratch_folder(void)
{
	const char *t = getenv("TMPDIR");
	return t && *t ? t : "/tmp";
}

/* A name in the folder of target, or in folder when it is not NULL: DIR/.BASE.XXXXXX.SUFFIX with
 * XXXXXX from a counter mixed with the pid and the time; *fd the file created exclusively, or -1
 * with errno set. */
static char *unique(const char *target, const char *folder, const char *suffix, int *fd)
{
	static uint32_t counter;
	const char *slash = strrchr(target, '/');
	size_t dirlen = slash ? (size_t)(slash - target + 1) : 0;
	const char *base = target + dirlen;
	const char *dir = target;
	if (folder) {
		dir = folder;
		dirlen = strlen(folder) + 1;
	}
	size_t n = strlen(base) + dirlen + strlen(suffix) + 16;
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
		if (folder)
			snprintf(name, n, "%s/.%s.%s.%s", dir, base, r, suffix);
		else
			snprintf(name, n, "%.*s.%s.%s.%s", (int)dirlen, dir, base, r, suffix);
		*fd = open(name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
		if (*fd >= 0 || errno != EEXIST)
			return name;
	}
	return name;    /* fd -1, errno EEXIST */
}

/* What path is: 0 with *through set when it exists and is not a regular file (a character
 * device, a FIFO, a socket, or a symbolic link of the user's or root's leading to one of them,
 * as /dev/stdout does); 0 with *through clear when it is missing, a regular file or another
 * link (replaced, never followed); -1 with err set for a directory or a block device. */
static int kind(Outset *s, const char *path, int *through)
{
	char e1[512];
	struct stat st, to;
	*through = 0;
	if (lstat(path, &st) != 0)
		return 0;    /* missing, or unreachable: creating the temporary says why */
	if (S_ISLNK(st.st_mode)) {
		if (stat(path, &to) != 0 || S_ISREG(to.st_mode) || S_ISDIR(to.st_mode) ||
		    (st.st_uid != geteuid() && st.st_uid != 0))
			return 0;
		st = to;
	}
	if (S_ISDIR(st.st_mode))
		return fail(s, "cannot write '%s': %s", ESC(e1, path), strerror(EISDIR));
	if (S_ISBLK(st.st_mode))
		return fail(s, "cannot write '%s': it is a block device, which is never written",
		            ESC(e1, path));
	*through = !S_ISREG(st.st_mode);
	return 0;
}

static int add_entry(Outset *s, const char *path, int through, int tfd);

/* The descriptor a path names as bash's redirections read it: /dev/stdout 1, /dev/stderr 2,
 * /dev/fd/N and /proc/self/fd/N N; -1 for any other path.  Such a path is written through that
 * descriptor (its links lead to whatever the descriptor is: a file, a pipe, a socket, which
 * reopening by name would truncate, refuse or replace). */
static int names_descriptor(const char *path)
{
	static const char *const dirs[] = {"/dev/fd/", "/proc/self/fd/"};
	if (!strcmp(path, "/dev/stdout"))
		return 1;
	if (!strcmp(path, "/dev/stderr"))
		return 2;
	for (int k = 0; k < 2; k++) {
		size_t n = strlen(dirs[k]);
		if (strncmp(path, dirs[k], n) || !path[n] || strlen(path + n) > 6 ||
		    strspn(path + n, "0123456789") != strlen(path + n))
			continue;
		return atoi(path + n);
	}
	return -1;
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
	int fd = names_descriptor(path), through = 0;
	if (fd >= 0)
		return outset_add_fd(s, path, fd);
	if (kind(s, path, &through))
		return -1;
	return add_entry(s, path, through, -1);
}

int outset_add_fd(Outset *s, const char *name, int fd)
{
	char e1[512];
	if (s->done)
		return fail(s, "output set already committed or aborted");
	for (int i = 0; i < s->n; i++)
		if (!s->e[i]->dropped && !strcmp(s->e[i]->target, name))
			return fail(s, "'%s' is written twice", ESC(e1, name));
	int mine = fcntl(fd, F_DUPFD_CLOEXEC, 3);
	if (mine < 0)
		return fail(s, "cannot write '%s': %s", ESC(e1, name), strerror(errno));
	int i = add_entry(s, name, 1, mine);
	if (i < 0)
		close(mine);
	return i;
}

void outset_nowait(Outset *s)
{
	s->nowait = 1;
}

/* A new entry for target: through (tfd given, or -1 to open at the commit) or renamed. */
static int add_entry(Outset *s, const char *path, int through, int tfd)
{
	char e1[512];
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
	e->through = through;
	e->tfd = tfd;
	install_handlers();
	sigset_t old;
	block(&old);    /* the temporary is on the live list from its creation */
	e->tmp = unique(path, through ? scratch_folder() : NULL, "part", &e->fd);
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
#ifdef OUTSET_FAULTS
	if (i == outset_fault_write) {    /* the stream's writes go to /dev/full */
		int full = open("/dev/full", O_WRONLY | O_CLOEXEC);
		if (full >= 0)
			dup2(full, e->fd), close(full);
	}
#endif
	e->f = fdopen(e->fd, "w");
	if (!e->f) {
		fail(s, "cannot write '%s': %s", ESC(e1, e->tmp), strerror(errno));
		return NULL;
	}
	e->fd = -1;
	return e->f;
}

/* The reason of a stream's earlier failed write, which stdio does not keep (only its error
 * flag): one more byte written at the end of the temporary, which is discarded anyway, fails
 * the same way (ENOSPC, EFBIG, EIO); 0 when it does not. */
static int lost_reason(int fd)
{
	struct stat st;
	errno = 0;
	if (fstat(fd, &st) != 0)
		return 0;
	if ((S_ISREG(st.st_mode) ? pwrite(fd, "\n", 1, st.st_size) : write(fd, "\n", 1)) < 0)
		return errno;
	return 0;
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
			bad = 1, why = lost_reason(fileno(e->f));
		if (fclose(e->f) != 0 && !bad)
			bad = 1, why = errno;
		e->f = NULL;
	}
	if (e->fd >= 0) {
		if (close(e->fd) != 0 && !bad)
			bad = 1, why = errno;
		e->fd = -1;
	}
	if (bad && !why)
		return fail(s, "cannot write '%s': a write failed (its reason was not kept)",
		            ESC(e1, e->target));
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
	if (e->tfd >= 0)
		close(e->tfd);
	e->f = NULL;
	e->fd = e->tfd = -1;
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
	e->backup = unique(e->target, NULL, "old", &fd);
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
	if (e->through)
		return;    /* never renamed, never unlinked */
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

/* fsync path's file (a temporary, opened again by name: gnuplot wrote some by path) or, folder
 * set, the folder of path; 0, or -1 with errno set.  EINVAL (a file system that cannot sync) is
 * no failure. */
static int sync_path(const char *path, int folder)
{
	char *dir = NULL;
	if (folder) {
		const char *slash = strrchr(path, '/');
		size_t len = slash ? (size_t)(slash - path) : 0;
		if (!(dir = malloc(len + 2)))
			return errno = ENOMEM, -1;
		if (slash && !len)
			strcpy(dir, "/");
		else if (!slash)
			strcpy(dir, ".");
		else
			memcpy(dir, path, len), dir[len] = 0;
		TRACE("fsync-folder", dir);
	} else
		TRACE("fsync", path);
	int fd = open(dir ? dir : path, O_RDONLY | O_NOFOLLOW | O_CLOEXEC | (dir ? O_DIRECTORY : 0));
	free(dir);
	if (fd < 0)
		return -1;
	int r = fsync(fd) != 0 && errno != EINVAL ? -1 : 0, saved = errno;
	close(fd);
	errno = saved;
	return r;
}

/* The folder of target i is that of an earlier renamed entry: synced once. */
static int same_folder_before(const Outset *s, int i)
{
	const char *a = s->e[i]->target, *sa = strrchr(a, '/');
	size_t la = sa ? (size_t)(sa - a) : 0;
	for (int j = 0; j < i; j++) {
		const char *b = s->e[j]->target, *sb = strrchr(b, '/');
		size_t lb = sb ? (size_t)(sb - b) : 0;
		if (!s->e[j]->through && !sa == !sb && la == lb && !strncmp(a, b, la))
			return 1;
	}
	return 0;
}

/* Connect to the Unix socket at path (stream); the descriptor, or -1 with errno set. */
static int connect_socket(const char *path)
{
	struct sockaddr_un sa;
	memset(&sa, 0, sizeof sa);
	sa.sun_family = AF_UNIX;
	if (strlen(path) >= sizeof sa.sun_path)
		return errno = ENAMETOOLONG, -1;
	strcpy(sa.sun_path, path);
	int fd = socket(AF_UNIX, SOCK_STREAM, 0);
	if (fd < 0)
		return -1;
	fcntl(fd, F_SETFD, FD_CLOEXEC);
	while (connect(fd, (struct sockaddr *)&sa, sizeof sa) != 0)
		if (errno != EINTR) {
			int saved = errno;
			close(fd);
			return errno = saved, -1;
		}
	return fd;
}

/* Open e's through target for writing (a FIFO's open waits for a reader, unless the set is
 * nowait); 0, or -1 with err set. */
static int open_through(Outset *s, Entry *e)
{
	char e1[512];
	struct stat st;
	if (e->tfd >= 0)
		return 0;
	int fd;
	if (stat(e->target, &st) == 0 && S_ISSOCK(st.st_mode))
		fd = connect_socket(e->target);
	else
		while ((fd = open(e->target, O_WRONLY | O_NOCTTY | O_CLOEXEC |
		                                 (s->nowait ? O_NONBLOCK : 0))) < 0 && errno == EINTR)
			;
	if (fd < 0 && errno == ENXIO && s->nowait && S_ISFIFO(st.st_mode))
		return fail(s, "cannot write '%s': no process is reading the FIFO", ESC(e1, e->target));
	if (fd < 0)
		return fail(s, "cannot write '%s': %s", ESC(e1, e->target), strerror(errno));
	if (fstat(fd, &st) != 0 || S_ISREG(st.st_mode) || S_ISDIR(st.st_mode)) {
		close(fd);
		return fail(s, "cannot write '%s': it became a regular file or a folder while it was "
		            "written", ESC(e1, e->target));
	}
	if (s->nowait) {
		int fl = fcntl(fd, F_GETFL);
		if (fl >= 0)
			fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
	}
	e->tfd = fd;
	return 0;
}

/* Copy e's temporary into its opened through target and close it; 0, or -1 with err set. */
static int copy_through(Outset *s, Entry *e)
{
	char e1[512], buf[65536];
	int in = open(e->tmp, O_RDONLY | O_NOFOLLOW | O_CLOEXEC), r = 0;
	if (in < 0)
		return fail(s, "cannot read the temporary of '%s': %s", ESC(e1, e->target),
		            strerror(errno));
	for (;;) {
		ssize_t n = read(in, buf, sizeof buf);
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			r = fail(s, "cannot read the temporary of '%s': %s", ESC(e1, e->target),
			         strerror(errno));
			break;
		}
		if (n == 0)
			break;
		for (ssize_t off = 0; off < n && !r;) {
			ssize_t w = write(e->tfd, buf + off, (size_t)(n - off));
			if (w >= 0)
				off += w;
			else if (errno != EINTR)
				r = fail(s, "cannot write '%s': %s", ESC(e1, e->target), strerror(errno));
		}
		if (r)
			break;
	}
	close(in);
	if (close(e->tfd) != 0 && !r && errno != EINTR)
		r = fail(s, "cannot write '%s': %s", ESC(e1, e->target), strerror(errno));
	e->tfd = -1;
	return r;
}

int outset_commit(Outset *s)
{
	char e1[512];
	if (s->done)
		return fail(s, "output set already committed or aborted");
	int r = 0, kept = 0, moved = 0, synced = 1, n = 0;
	for (int i = 0; i < s->n; i++)    /* the dropped entries go to the end, out of the count */
		if (!s->e[i]->dropped) {
			Entry *e = s->e[i];
			s->e[i] = s->e[n];
			s->e[n++] = e;
		}
	int all = s->n;
	s->n = n;
	/* 1. check, with the signals free: a signal now removes the temporaries, nothing else */
	for (int i = 0; i < s->n && !r; i++)
		r = close_entry(s, s->e[i]);
	for (int i = 0; i < s->n && !r; i++) {
		Entry *e = s->e[i];
		struct stat st;
		int through = e->through;
		if (lstat(e->tmp, &st) != 0 || !S_ISREG(st.st_mode))
			r = fail(s, "cannot write '%s': its temporary is gone or replaced",
			         ESC(e1, e->target));
		else if (e->tfd < 0 && !(r = kind(s, e->target, &through)) && e->through && !through)
			r = fail(s, "cannot write '%s': it was a device, FIFO or socket and is no longer",
			         ESC(e1, e->target));
		else
			e->through = through;    /* a target that became a FIFO is written through */
	}
	/* 2. the new files on disk before any rename (as git and SQLite do) */
	for (int i = 0; i < s->n && !r; i++)
		if (!s->e[i]->through && sync_path(s->e[i]->tmp, 0) != 0)
			r = fail(s, "cannot write '%s': %s", ESC(e1, s->e[i]->target), strerror(errno));
	/* 3. every through target opened (a FIFO waits for its reader here, interruptible), then
	 * written: a closed pipe is an error (EPIPE), not the end of the program */
	for (int i = 0; i < s->n && !r; i++)
		if (s->e[i]->through)
			r = open_through(s, s->e[i]);
	struct sigaction pipe_ign, pipe_old;
	memset(&pipe_ign, 0, sizeof pipe_ign);
	pipe_ign.sa_handler = SIG_IGN;
	sigaction(SIGPIPE, &pipe_ign, &pipe_old);
	for (int i = 0; i < s->n && !r; i++)
		if (s->e[i]->through)
			r = copy_through(s, s->e[i]);
	sigaction(SIGPIPE, &pipe_old, NULL);
	/* 4. the renames, all or none, with the signals blocked */
	sigset_t old;
	block(&old);
	while (!r && kept < s->n &&
	       !(r = s->e[kept]->through ? 0 : keep_old(s, s->e[kept])))
		kept++;
	while (!r && moved < s->n) {
		Entry *e = s->e[moved];
		if (e->through)
			moved++;
		else if (FAULT_RENAME(moved) || (TRACE("rename", e->target), 0) ||
		         rename(e->tmp, e->target) != 0)
			r = fail(s, "cannot write '%s': %s", ESC(e1, e->target), strerror(errno));
		else
			e->live = 0, moved++;
	}
	/* 5. the folders on disk: the renames last */
	for (int i = 0; i < s->n && !r; i++)
		if (!s->e[i]->through && !same_folder_before(s, i) && sync_path(s->e[i]->target, 1))
			r = fail(s, "cannot write '%s': its folder cannot be synced: %s",
			         ESC(e1, s->e[i]->target), strerror(errno)), synced = 0;
	if (r) {
		/* entries below kept have their backups (or had no old file), below moved their new
		 * file in place; a failed keep_old left its entry as it was */
		for (int i = 0; i < kept; i++)
			restore(s->e[i], i < moved);
		if (!synced)
			for (int i = 0; i < kept; i++)
				if (!s->e[i]->through && !same_folder_before(s, i))
					sync_path(s->e[i]->target, 1);
	} else {
		for (int i = 0; i < s->n; i++)
			if (s->e[i]->had_old)
				unlink(s->e[i]->backup);
	}
	for (int i = 0; i < s->n; i++) {
		Entry *e = s->e[i];
		if (e->tfd >= 0)
			close(e->tfd), e->tfd = -1;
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
