/*
 * outset_test.c: the output-set writer of gen/outset.c, in a scratch folder.
 *
 * Requires: gen/outset.c compiled in with -DOUTSET_FAULTS (a failing rename, no hard links),
 *   a writable folder as argv[1].
 * Produces: "ok NAME" / "not ok NAME" per case; exit 1 on any failure.
 * Checks: a set replaces its targets together; a failure at any point (a directory in the way,
 *   a rename that fails, with links or with renames aside) leaves every old file and no
 *   temporary; a planted symbolic link is replaced, not followed; bad paths are refused with
 *   their reason; SIGTERM during a write leaves the old file and no .part; paths are escaped;
 *   a FIFO, a character device (/dev/null, /dev/full) and a descriptor are written through and
 *   stay what they were, a failing one leaving every regular target old; a FIFO without a
 *   reader is not waited for under outset_nowait; a stream's failed write is reported with its
 *   reason; every new file is synced before its rename and its folder after the renames.
 */
#include "outset.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"

extern int outset_fault_rename, outset_fault_nolink, outset_fault_write;
extern void (*outset_trace)(const char *what, const char *path);

static const char *dir;
static char err[1024];

static char *path(const char *name)
{
	static char buf[4][4096];
	static int k;
	k = (k + 1) % 4;
	snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
	return buf[k];
}

static void put(const char *name, const char *text)
{
	FILE *f = fopen(path(name), "w");
	fputs(text, f);
	fclose(f);
}

/* The file's first line ("" when missing). */
static const char *get(const char *name)
{
	static char buf[256];
	buf[0] = 0;
	FILE *f = fopen(path(name), "r");
	if (f) {
		if (!fgets(buf, sizeof buf, f))
			buf[0] = 0;
		fclose(f);
	}
	return buf;
}

/* Files of the folder (and of the temporary folder, TMPDIR) whose names start with '.'
 * (temporaries and backups), other than . and .. */
static int hidden_files(int quiet)
{
	int n = 0;
	DIR *t = opendir(getenv("TMPDIR"));
	for (struct dirent *e; t && (e = readdir(t));)
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
			if (!quiet)
				fprintf(stderr, "  left behind in TMPDIR: %s\n", e->d_name);
			n++;
		}
	if (t)
		closedir(t);
	DIR *d = opendir(dir);
	for (struct dirent *e; d && (e = readdir(d));)
		if (e->d_name[0] == '.' && strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
			if (!quiet)
				fprintf(stderr, "  left behind: %s\n", e->d_name);
			n++;
		}
	if (d)
		closedir(d);
	return n;
}

static int hidden(void)
{
	return hidden_files(0);
}

static void clean(void)
{
	static const char *const names[] = {"a", "b", "c", "d", "outside", "link", "fifo", "got",
	                                    "tmp", NULL};
	for (int i = 0; names[i]; i++)
		unlink(path(names[i]));
	rmdir(path("c"));
}

/* Three targets a, b, c with new contents; old a and b exist. */
static Outset *three(void)
{
	clean();
	put("a", "old a\n");
	put("b", "old b\n");
	Outset *s = outset_new(err, sizeof err);
	static const char *const names[] = {"a", "b", "c"};
	for (int i = 0; i < 3; i++) {
		int k = outset_add(s, path(names[i]));
		EXPECT(k == i, "add %s: %d (%s)", names[i], k, err);
		if (k == i)
			fprintf(outset_file(s, k), "new %s\n", names[i]);
	}
	return s;
}

static void test_commit(void)
{
	Outset *s = three();
	EXPECT(hidden_files(1) == 3, "three temporaries while writing");
	EXPECT(outset_commit(s) == 0, "commit: %s", err);
	EXPECT(!strcmp(get("a"), "new a\n") && !strcmp(get("b"), "new b\n") &&
	       !strcmp(get("c"), "new c\n"), "every target replaced");
	EXPECT(hidden() == 0, "no temporary or backup after a commit");
	struct stat st;
	EXPECT(stat(path("c"), &st) == 0 && (st.st_mode & 0777) == (0644 & ~(unsigned)umask(022)),
	       "mode 0644 under the umask: %o", (unsigned)st.st_mode & 0777);
	outset_free(s);
}

static void all_old(const char *when)
{
	EXPECT(!strcmp(get("a"), "old a\n") && !strcmp(get("b"), "old b\n"), "%s: old a and b kept",
	       when);
	EXPECT(access(path("c"), F_OK) != 0 || !strcmp(get("c"), ""), "%s: no new c", when);
	EXPECT(hidden() == 0, "%s: no temporary or backup left", when);
}

static void test_directory_in_the_way(void)
{
	Outset *s = three();
	mkdir(path("c"), 0755);
	EXPECT(outset_commit(s) != 0 && strstr(err, "Is a directory") && strstr(err, "/c'"),
	       "a directory named c: %s", err);
	all_old("a directory named c");
	outset_free(s);
	rmdir(path("c"));
}

static void test_failed_rename(void)
{
	for (int nolink = 0; nolink < 2; nolink++)
		for (int at = 0; at < 3; at++) {
			Outset *s = three();
			outset_fault_rename = at;
			outset_fault_nolink = nolink;
			int r = outset_commit(s);
			outset_fault_rename = -1;
			outset_fault_nolink = 0;
			char when[64];
			snprintf(when, sizeof when, "rename %d fails%s", at, nolink ? ", no links" : "");
			EXPECT(r != 0 && strstr(err, "Input/output error"), "%s: %d %s", when, r, err);
			all_old(when);
			EXPECT(access(path("c"), F_OK) != 0, "%s: c does not exist", when);
			outset_free(s);
		}
}

/* abort, free without commit, drop */
static void test_abort(void)
{
	Outset *s = three();
	outset_abort(s);
	all_old("abort");
	outset_free(s);
	s = three();
	outset_free(s);    /* freeing an uncommitted set aborts it */
	all_old("free without commit");
	s = three();
	outset_drop(s, 1);
	EXPECT(outset_commit(s) == 0, "commit without b: %s", err);
	EXPECT(!strcmp(get("a"), "new a\n") && !strcmp(get("b"), "old b\n") &&
	       !strcmp(get("c"), "new c\n"), "a dropped entry keeps its old file");
	EXPECT(hidden() == 0, "drop: nothing left");
	outset_free(s);
}

static void test_symlink_not_followed(void)
{
	clean();
	put("outside", "precious\n");
	EXPECT(symlink(path("outside"), path("link")) == 0, "symlink");
	Outset *s = outset_new(err, sizeof err);
	int k = outset_add(s, path("link"));
	fputs("new\n", outset_file(s, k));
	EXPECT(outset_commit(s) == 0, "commit over a symlink: %s", err);
	struct stat st;
	EXPECT(lstat(path("link"), &st) == 0 && S_ISREG(st.st_mode), "the link is replaced");
	EXPECT(!strcmp(get("outside"), "precious\n"), "its target is untouched");
	outset_free(s);
}

static void test_temp_path(void)
{
	clean();
	put("a", "old a\n");
	Outset *s = outset_new(err, sizeof err);
	int k = outset_add(s, path("a"));
	const char *t = outset_temp(s, k);
	EXPECT(t && strstr(t, "/.a.") && strstr(t, ".part"), "temporary name: %s", t ? t : err);
	FILE *f = fopen(t, "w");    /* as gnuplot would */
	fputs("by path\n", f);
	fclose(f);
	EXPECT(!strcmp(get("a"), "old a\n"), "old a until the commit");
	EXPECT(outset_commit(s) == 0 && !strcmp(get("a"), "by path\n"), "commit: %s", err);
	EXPECT(hidden() == 0, "nothing left");
	outset_free(s);
}

static void test_refused(void)
{
	clean();
	Outset *s = outset_new(err, sizeof err);
	EXPECT(outset_add(s, "") < 0 && strstr(err, "empty"), "empty path: %s", err);
	char p[4200];
	snprintf(p, sizeof p, "%s/", dir);
	EXPECT(outset_add(s, p) < 0 && strstr(err, "names a directory"), "DIR/: %s", err);
	EXPECT(outset_add(s, dir) < 0 && strstr(err, "Is a directory"), "DIR: %s", err);
	EXPECT(outset_add(s, path("..")) < 0 && strstr(err, "names a directory"), "..: %s", err);
	EXPECT(outset_add(s, path("no/such/x")) < 0 && strstr(err, "No such file or directory"),
	       "missing folder: %s", err);
	EXPECT(outset_add(s, path("a")) == 0, "a: %s", err);
	EXPECT(outset_add(s, path("a")) < 0 && strstr(err, "written twice"), "twice: %s", err);
	EXPECT(outset_commit(s) == 0 && access(path("a"), F_OK) == 0, "the good one: %s", err);
	EXPECT(outset_commit(s) < 0, "a second commit is refused");
	outset_free(s);
	EXPECT(hidden() == 0, "nothing left");
}

/* A child writes half a file and is killed by SIGTERM before its commit. */
static void test_signal(void)
{
	clean();
	put("a", "old a\n");
	fflush(NULL);
	pid_t pid = fork();
	if (pid == 0) {
		Outset *s = outset_new(err, sizeof err);
		int k = outset_add(s, path("a"));
		fputs("half a", outset_file(s, k));
		fflush(outset_file(s, k));
		raise(SIGTERM);
		_exit(0);    /* not reached */
	}
	int st = 0;
	waitpid(pid, &st, 0);
	EXPECT(WIFSIGNALED(st) && WTERMSIG(st) == SIGTERM, "the child died of SIGTERM: %d", st);
	EXPECT(!strcmp(get("a"), "old a\n"), "old a kept");
	EXPECT(hidden() == 0, "no .part left");
}

/* A child reading the FIFO into "got"; its pid. */
static pid_t reader(void)
{
	fflush(NULL);
	pid_t pid = fork();
	if (pid == 0) {
		int in = open(path("fifo"), O_RDONLY), out = open(path("got"), O_WRONLY | O_CREAT, 0644);
		char buf[256];
		ssize_t n;
		while (in >= 0 && out >= 0 && (n = read(in, buf, sizeof buf)) > 0)
			if (write(out, buf, (size_t)n) != n)
				break;
		_exit(0);
	}
	return pid;
}

/* a (regular) and a FIFO with a reader in one set: the FIFO gets the bytes, stays a FIFO */
static void test_fifo(void)
{
	clean();
	put("a", "old a\n");
	EXPECT(mkfifo(path("fifo"), 0644) == 0, "mkfifo: %s", strerror(errno));
	pid_t pid = reader();
	Outset *s = outset_new(err, sizeof err);
	int a = outset_add(s, path("a")), f = outset_add(s, path("fifo"));
	EXPECT(a == 0 && f == 1, "add: %s", err);
	fputs("new a\n", outset_file(s, a));
	fputs("through the fifo\n", outset_file(s, f));
	EXPECT(outset_commit(s) == 0, "commit: %s", err);
	waitpid(pid, NULL, 0);
	struct stat st;
	EXPECT(lstat(path("fifo"), &st) == 0 && S_ISFIFO(st.st_mode), "the FIFO is still a FIFO");
	EXPECT(!strcmp(get("got"), "through the fifo\n"), "its reader got: '%s'", get("got"));
	EXPECT(!strcmp(get("a"), "new a\n"), "the regular target replaced");
	EXPECT(hidden() == 0, "nothing left");
	outset_free(s);
}

/* a FIFO nobody reads: under outset_nowait the commit fails at once, every old file kept */
static void test_fifo_nowait(void)
{
	clean();
	put("a", "old a\n");
	mkfifo(path("fifo"), 0644);
	Outset *s = outset_new(err, sizeof err);
	outset_add(s, path("a"));
	outset_add(s, path("fifo"));
	fputs("new a\n", outset_file(s, 0));
	fputs("nobody\n", outset_file(s, 1));
	outset_nowait(s);
	alarm(10);    /* a wait would be the failure: end it */
	int r = outset_commit(s);
	alarm(0);
	EXPECT(r != 0 && strstr(err, "/fifo'") && strstr(err, "no process is reading"),
	       "no reader: %d %s", r, err);
	EXPECT(!strcmp(get("a"), "old a\n") && hidden() == 0, "old a, nothing left");
	struct stat st;
	EXPECT(lstat(path("fifo"), &st) == 0 && S_ISFIFO(st.st_mode), "the FIFO is still a FIFO");
	outset_free(s);
}

/* /dev/null, and a link of ours to it, are written through and stay character devices;
 * /dev/full fails with ENOSPC naming it, before any regular target changes */
static void test_devices(void)
{
	clean();
	put("a", "old a\n");
	EXPECT(symlink("/dev/null", path("link")) == 0, "symlink");
	Outset *s = outset_new(err, sizeof err);
	int d = outset_add(s, "/dev/null"), l = outset_add(s, path("link"));
	EXPECT(d >= 0 && l >= 0, "add: %s", err);
	fputs("x\n", outset_file(s, d));
	fputs("y\n", outset_file(s, l));
	EXPECT(outset_commit(s) == 0, "commit: %s", err);
	struct stat st;
	EXPECT(stat("/dev/null", &st) == 0 && S_ISCHR(st.st_mode), "/dev/null is a device still");
	EXPECT(lstat(path("link"), &st) == 0 && S_ISLNK(st.st_mode), "the link is a link still");
	outset_free(s);
	s = outset_new(err, sizeof err);
	outset_add(s, path("a"));
	fputs("new a\n", outset_file(s, 0));
	EXPECT(outset_add(s, "/dev/full") == 1, "add /dev/full: %s", err);
	fputs("z\n", outset_file(s, 1));
	EXPECT(outset_commit(s) != 0 && strstr(err, "'/dev/full': No space left on device"),
	       "/dev/full: %s", err);
	EXPECT(stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode), "/dev/full is a device still");
	EXPECT(!strcmp(get("a"), "old a\n") && hidden() == 0, "old a, nothing left");
	outset_free(s);
}

/* a descriptor of the caller's (a pipe): written through, the caller's own left open */
static void test_descriptor(void)
{
	clean();
	int p[2];
	EXPECT(pipe(p) == 0, "pipe");
	Outset *s = outset_new(err, sizeof err);
	int k = outset_add_fd(s, "standard output", p[1]);
	EXPECT(k == 0, "add_fd: %s", err);
	fputs("piped\n", outset_file(s, k));
	char name[32];    /* /dev/fd/N names the descriptor itself, as in bash */
	snprintf(name, sizeof name, "/dev/fd/%d", p[1]);
	int n = outset_add(s, name);
	EXPECT(n == 1, "add %s: %s", name, err);
	fputs("by name\n", outset_file(s, n));
	EXPECT(outset_commit(s) == 0, "commit: %s", err);
	close(p[1]);
	char buf[64] = {0};
	EXPECT(read(p[0], buf, sizeof buf - 1) == 14 && !strcmp(buf, "piped\nby name\n"),
	       "read: '%s'", buf);
	close(p[0]);
	outset_free(s);
	s = outset_new(err, sizeof err);
	EXPECT(outset_add(s, "/dev/fd/999999") < 0 && strstr(err, "Bad file descriptor"),
	       "a descriptor not open: %s", err);
	outset_free(s);
}

/* a stream whose writes fail (ENOSPC): the commit names the target and the reason */
static void test_write_reason(void)
{
	clean();
	put("a", "old a\n");
	Outset *s = outset_new(err, sizeof err);
	outset_add(s, path("a"));
	outset_fault_write = 0;
	FILE *f = outset_file(s, 0);
	outset_fault_write = -1;
	for (int i = 0; i < 10000; i++)    /* past stdio's buffer: the failure comes mid-stream */
		fputs("a line of the output\n", f);
	EXPECT(outset_commit(s) != 0 && strstr(err, "/a': No space left on device"),
	       "the reason: %s", err);
	EXPECT(!strcmp(get("a"), "old a\n") && hidden() == 0, "old a, nothing left");
	outset_free(s);
}

static char trace[64][256];
static int ntrace;

static void record(const char *what, const char *p)
{
	const char *base = strrchr(p, '/');
	if (ntrace < 64)
		snprintf(trace[ntrace++], sizeof trace[0], "%s %s", what,
		         !strcmp(what, "fsync-folder") ? "DIR" : base ? base + 1 : p);
}

/* fsync of every temporary, then the renames, then one fsync of their folder */
static void test_sync_order(void)
{
	Outset *s = three();
	ntrace = 0;
	outset_trace = record;
	EXPECT(outset_commit(s) == 0, "commit: %s", err);
	outset_trace = NULL;
	static const char *const want[] = {"fsync .a.", "fsync .b.", "fsync .c.", "rename a",
	                                   "rename b", "rename c", "fsync-folder DIR"};
	int n = (int)(sizeof want / sizeof want[0]);
	EXPECT(ntrace == n, "%d steps, want %d", ntrace, n);
	for (int i = 0; i < n && i < ntrace; i++)
		EXPECT(!strncmp(trace[i], want[i], strlen(want[i])), "step %d: '%s', want '%s...'", i,
		       trace[i], want[i]);
	outset_free(s);
}

static void test_escape(void)
{
	char buf[64];
	EXPECT(!strcmp(outset_escape(buf, sizeof buf, "a\nb\x1b[31mc\\d\te"),
	               "a\\nb\\x1b[31mc\\\\d\\te"), "escaped: %s", buf);
	EXPECT(!strcmp(outset_escape(buf, 8, "abcdefgh"), "abcd..."), "truncated: %s", buf);
	EXPECT(!strcmp(outset_escape(buf, 8, "abcdefg"), "abcdefg"), "exactly fits: %s", buf);
	EXPECT(!strcmp(outset_escape(buf, 8, "abc\n\n\n"), "abc..."), "no half escape: %s", buf);
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		fprintf(stderr, "usage: outset_test DIR\n");
		return 2;
	}
	dir = argv[1];
	mkdir(dir, 0755);
	static char tmpdir[4096];    /* the through targets' temporaries go there */
	snprintf(tmpdir, sizeof tmpdir, "%s.tmp", dir);
	mkdir(tmpdir, 0755);
	setenv("TMPDIR", tmpdir, 1);
	run("outset-commit", test_commit);
	run("outset-directory-in-the-way", test_directory_in_the_way);
	run("outset-failed-rename-restores", test_failed_rename);
	run("outset-abort", test_abort);
	run("outset-symlink-not-followed", test_symlink_not_followed);
	run("outset-temp-path", test_temp_path);
	run("outset-refused", test_refused);
	run("outset-signal", test_signal);
	run("outset-escape", test_escape);
	run("outset-fifo-through", test_fifo);
	run("outset-fifo-nowait", test_fifo_nowait);
	run("outset-devices-through", test_devices);
	run("outset-descriptor-through", test_descriptor);
	run("outset-write-reason", test_write_reason);
	run("outset-sync-order", test_sync_order);
	clean();
	return failures != 0;
}
