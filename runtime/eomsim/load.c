/*
 * load.c: from a model file to a loaded RtModel, through a cache of compiled models.
 *
 * Requires: load.h, the generator (gen/eomgen.h, libeomgen: pipeline_run, which writes the
 *   model's files and its registry and owns the error frame, and emit_template_names), home.h
 *   (the templates' and eom.h's folders beside the install), a C compiler, dlopen, Linux's
 *   /proc/self/fd.
 * Produces: rt_load.  The key of a model is its text, the version, a hash of this program's
 *   own file (the generator is linked in), of every template in emit_template_names (the
 *   emitter's one table, in its order) and of eom.h, and the compiler command with its flags.
 *   An entry is the folder CACHE/HASH (CACHE: $XDG_CACHE_HOME/eomgen, else ~/.cache/eomgen,
 *   made 0700) holding the generated C, model.so and the key file: the key, then the SHA-256
 *   of model.so's bytes.  It is built whole in a temporary folder CACHE/tmp-XXXXXX and renamed
 *   into place, so that a half-built entry never carries the final name.
 *   Trust, as ssh and git trust their private files: CACHE, the entry, its key and its model.so
 *   are each opened without following a link (O_NOFOLLOW; the entry and its files by openat
 *   from the folder's descriptor) and checked by fstat on that descriptor: this user's own
 *   (the effective uid), not writable by group or others, a folder or a regular file.  The
 *   object's hash is computed from the descriptor checked and must equal the key's; only then
 *   is it dlopened, through /proc/self/fd/N of that same descriptor, so that no rename, link or
 *   replacement between check and load can change what is loaded (and no one but the user can
 *   write the file the descriptor holds).  A cache folder, entry, key or object that fails the
 *   check is never loaded nor touched: a warning names it and the reason, and the run builds
 *   in a temporary folder, as with --no-cache.  An entry with another key is rebuilt silently;
 *   one whose object does not match its hash or does not load is rebuilt with a warning.
 *   Every later path under CACHE goes through /proc/self/fd/N of CACHE's descriptor, never
 *   through its name again.  A built object is made writable by the user alone before its hash
 *   is taken.  The compiler runs from an argument vector (fork, execvp; no shell): --cc's and
 *   --cflags' words split at white space (no quoting), then -fPIC -I EOM.H'S FOLDER -c for
 *   each generated C file (as many at once as there are processors), then -fPIC -shared -o
 *   model.so with their objects (removed after), by the build folder's own path (the object is then
 *   opened from the folder's descriptor: a path swapped meanwhile cannot put another there),
 *   in the caller's working directory.  A compiler that fails is reported by its exit status
 *   or its signal; one that succeeds without a loadable model.so (--cflags -E,
 *   -Wl,--version) is an error naming --cc and --cflags.
 *   The generator runs in-process, on a thread with the stack it needs, so that its messages
 *   are eomgen's own.
 *   The cache is bounded: EOMSIM_CACHE_SIZE (bytes, or with K, M, G, T; 0: no limit; default
 *   256M) is checked after every build, and the entries least recently used go first (a use
 *   touches the entry's key file; the key's time is the entry's), never the entry just built,
 *   never one used since this run began (another run's), never a tmp- folder (another run's
 *   build).  An entry goes by a rename to a tmp- name first,
 *   so that no run ever sees half of one under its final name; an object is dlopened before
 *   its folder can be pruned, so that a run whose entry goes away keeps what it loaded.
 * Breaks: an interrupted build leaves its tmp- folder, removed by a later build after an hour.
 *   Two runs pruning at once may both remove an entry the other counted: the cache then ends
 *   below its limit, never above it for long, and a file that vanished is never an error.
 *   A flag cannot hold white space (there is no quoting).  Entries made before the object's
 *   hash was recorded are rebuilt once.
 */
#include "load.h"
#include "eomgen.h"
#include "home.h"

#include <ctype.h>
#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#ifndef EOMRT_INCLUDE
#define EOMRT_INCLUDE "runtime"
#endif

#define LOAD_STALE_SECONDS 3600
#define LOAD_PATH 4096          /* a folder's path; an entry's is LOAD_DIR, a file's LOAD_FILE */
#define LOAD_DIR (LOAD_PATH + 32)
#define LOAD_FILE (LOAD_DIR + 512)
#define LOAD_MAX_MODEL (16u << 20)
#define LOAD_SIZE_VAR "EOMSIM_CACHE_SIZE"
#define LOAD_SIZE_DEFAULT ((uint64_t)256 << 20)

#define LOAD_SHA_LINE "model.so sha256 "        /* the key file's last line: this, 64 digits */
#define LOAD_SHA_LEN (sizeof LOAD_SHA_LINE - 1 + 64 + 1)

/* A growing buffer (malloc), ended by a NUL. */
typedef struct {
	char *s;
	size_t len, cap;
	int oom;
} Buf;

static void buf_add(Buf *b, const char *p, size_t n)
{
	if (b->oom)
		return;
	if (b->len + n + 1 > b->cap) {
		size_t cap = b->cap ? b->cap : 256;
		while (cap < b->len + n + 1)
			cap *= 2;
		char *s = realloc(b->s, cap);
		if (!s) {
			b->oom = 1;
			return;
		}
		b->s = s;
		b->cap = cap;
	}
	memcpy(b->s + b->len, p, n);
	b->len += n;
	b->s[b->len] = 0;
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void buf_printf(Buf *b, const char *fmt, ...)
{
	char tmp[8192];
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
	va_end(ap);
	if (n < 0 || (size_t)n >= sizeof tmp)
		b->oom = 1;
	else
		buf_add(b, tmp, (size_t)n);
}

/* A whole file or stream, NUL-ended, into b; 0, or -1 with errno. */
static int read_all(FILE *f, Buf *b, size_t limit)
{
	char chunk[65536];
	size_t n;
	while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) {
		buf_add(b, chunk, n);
		if (b->len > limit)
			break;
	}
	buf_add(b, "", 0);
	if (ferror(f))
		return -1;
	if (b->oom) {
		errno = ENOMEM;
		return -1;
	}
	return 0;
}

static int read_path(const char *path, Buf *b, size_t limit)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return -1;
	int st = read_all(f, b, limit);
	int e = errno;
	fclose(f);
	errno = e;
	return st;
}

/* FNV-1a, 64 bits: the entry's name (the key file itself decides whether it matches). */
static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
	const unsigned char *c = p;
	for (size_t i = 0; i < n; i++)
		h = (h ^ c[i]) * 0x100000001b3u;
	return h;
}
#define FNV_INIT 0xcbf29ce484222325u

/* The hash of a file's bytes, or 0 when it cannot be read or is not a regular file (opened
 * without blocking: a FIFO or device in its place is left to the generator to refuse, by name). */
static uint64_t hash_file(const char *path)
{
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	struct stat st;
	if (fd < 0)
		return 0;
	FILE *f = fstat(fd, &st) == 0 && S_ISREG(st.st_mode) ? fdopen(fd, "rb") : NULL;
	if (!f) {
		close(fd);
		return 0;
	}
	char chunk[65536];
	size_t n;
	uint64_t h = FNV_INIT;
	while ((n = fread(chunk, 1, sizeof chunk, f)) > 0)
		h = fnv(h, chunk, n);
	fclose(f);
	return h;
}

/* SHA-256 (FIPS 180-4) of the object's bytes, recorded in its entry's key at build time and
 * checked before it is loaded: unlike the FNV-1a that names an entry, a planted object cannot
 * be made to match it. */
typedef struct {
	uint32_t h[8];
	unsigned char block[64];
	size_t used;            /* bytes in block */
	uint64_t bytes;         /* all bytes added */
} Sha256;

static const uint32_t sha_k[64] = {
	0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
	0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
	0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
	0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
	0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
	0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
	0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
	0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
	0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
	0xc67178f2};

static uint32_t ror(uint32_t x, int n)
{
	return x >> n | x << (32 - n);
}

static void sha_block(Sha256 *s, const unsigned char *p)
{
	uint32_t w[64], v[8];
	for (int i = 0; i < 16; i++)
		w[i] = (uint32_t)p[4 * i] << 24 | (uint32_t)p[4 * i + 1] << 16 |
		       (uint32_t)p[4 * i + 2] << 8 | (uint32_t)p[4 * i + 3];
	for (int i = 16; i < 64; i++)
		w[i] = w[i - 16] + (ror(w[i - 15], 7) ^ ror(w[i - 15], 18) ^ w[i - 15] >> 3) + w[i - 7] +
		       (ror(w[i - 2], 17) ^ ror(w[i - 2], 19) ^ w[i - 2] >> 10);
	memcpy(v, s->h, sizeof v);
	for (int i = 0; i < 64; i++) {
		uint32_t t1 = v[7] + (ror(v[4], 6) ^ ror(v[4], 11) ^ ror(v[4], 25)) +
		              ((v[4] & v[5]) ^ (~v[4] & v[6])) + sha_k[i] + w[i];
		uint32_t t2 = (ror(v[0], 2) ^ ror(v[0], 13) ^ ror(v[0], 22)) +
		              ((v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]));
		memmove(v + 1, v, 7 * sizeof *v);
		v[4] += t1;
		v[0] = t1 + t2;
	}
	for (int i = 0; i < 8; i++)
		s->h[i] += v[i];
}

static void sha_init(Sha256 *s)
{
	static const uint32_t h0[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
	                               0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
	memcpy(s->h, h0, sizeof h0);
	s->used = 0;
	s->bytes = 0;
}

static void sha_add(Sha256 *s, const unsigned char *p, size_t n)
{
	s->bytes += n;
	while (n) {
		size_t k = 64 - s->used < n ? 64 - s->used : n;
		memcpy(s->block + s->used, p, k);
		s->used += k;
		p += k;
		n -= k;
		if (s->used == 64) {
			sha_block(s, s->block);
			s->used = 0;
		}
	}
}

/* The digest as 64 lowercase hexadecimal digits and a NUL. */
static void sha_hex(Sha256 *s, char hex[65])
{
	uint64_t bits = s->bytes * 8;
	unsigned char pad[72] = {0x80};
	size_t n = (s->used < 56 ? 56 : 120) - s->used;
	for (int i = 0; i < 8; i++)
		pad[n + (size_t)i] = (unsigned char)(bits >> (56 - 8 * i));
	sha_add(s, pad, n + 8);
	for (int i = 0; i < 8; i++)
		snprintf(hex + 8 * i, 9, "%08lx", (unsigned long)s->h[i]);
}

/* The SHA-256 of the whole file fd (read from its start, whatever its offset); 0, or -1 with
 * errno. */
static int sha_fd(int fd, char hex[65])
{
	Sha256 s;
	unsigned char chunk[65536];
	off_t at = 0;
	ssize_t n;
	sha_init(&s);
	while ((n = pread(fd, chunk, sizeof chunk, at)) != 0) {
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0)
			return -1;
		sha_add(&s, chunk, (size_t)n);
		at += n;
	}
	sha_hex(&s, hex);
	return 0;
}

int rt_model_is_file(const char *arg)
{
	size_t n = strlen(arg);
	return !strcmp(arg, "-") || strchr(arg, '/') || (n > 6 && !strcmp(arg + n - 6, ".model"));
}

/* A folder and its parents, mode 0700 for those made; 0, or -1 with errno. */
static int make_dirs(char *path)
{
	struct stat st;
	for (char *c = path + 1;; c++) {
		if (*c && *c != '/')
			continue;
		char keep = *c;
		*c = 0;
		int bad = mkdir(path, 0700) != 0 && errno != EEXIST;
		*c = keep;
		if (bad)
			return -1;
		if (!keep)
			break;
	}
	if (stat(path, &st) != 0)
		return -1;
	if (!S_ISDIR(st.st_mode)) {
		errno = ENOTDIR;
		return -1;
	}
	return 0;
}

/* A folder of plain files (a build folder or an entry) and the folder itself. */
static void remove_flat(const char *dir)
{
	DIR *d = opendir(dir);
	if (d) {
		struct dirent *e;
		char p[LOAD_FILE];
		while ((e = readdir(d)))
			if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") &&
			    snprintf(p, sizeof p, "%s/%s", dir, e->d_name) < (int)sizeof p)
				unlink(p);
		closedir(d);
	}
	rmdir(dir);
}

/* Builds that died (an interrupted run) leave their tmp- folders: those older than an hour go. */
static void sweep_stale(const char *cache)
{
	DIR *d = opendir(cache);
	if (!d)
		return;
	struct dirent *e;
	char p[LOAD_FILE];
	struct stat st;
	time_t now = time(NULL);
	while ((e = readdir(d)))
		if (!strncmp(e->d_name, "tmp-", 4) &&
		    snprintf(p, sizeof p, "%s/%s", cache, e->d_name) < (int)sizeof p &&
		    lstat(p, &st) == 0 && S_ISDIR(st.st_mode) && now - st.st_mtime > LOAD_STALE_SECONDS)
			remove_flat(p);
	closedir(d);
}

/* ---- the bound on the cache: least recently used entries go first ---- */

typedef struct {
	char name[17];
	struct timespec used;   /* the key file's mtime (the folder's, without a key) */
	uint64_t size;          /* its files' bytes */
} Entry;

/* An entry's name: 16 hexadecimal digits, as rt_load makes them. */
static int entry_name(const char *s)
{
	size_t n = 0;
	while (n < 17 && isxdigit((unsigned char)s[n]))
		n++;
	return n == 16 && !s[n];
}

/* When the entry dir was last used: its key's mtime, else the folder's; -1 when it is gone. */
static int entry_used(const char *dir, struct timespec *t)
{
	char p[LOAD_FILE];
	struct stat st;
	snprintf(p, sizeof p, "%s/key", dir);
	if (lstat(p, &st) != 0 && lstat(dir, &st) != 0)
		return -1;
	*t = st.st_mtim;
	return 0;
}

static uint64_t flat_size(const char *dir)
{
	DIR *d = opendir(dir);
	uint64_t size = 0;
	if (!d)
		return 0;
	struct dirent *e;
	char p[LOAD_FILE];
	struct stat st;
	while ((e = readdir(d)))
		if (snprintf(p, sizeof p, "%s/%s", dir, e->d_name) < (int)sizeof p &&
		    lstat(p, &st) == 0 && S_ISREG(st.st_mode))
			size += (uint64_t)st.st_size;
	closedir(d);
	return size;
}

/* Whether a is earlier than b. */
static int before(const struct timespec *a, const struct timespec *b)
{
	return a->tv_sec != b->tv_sec ? a->tv_sec < b->tv_sec : a->tv_nsec < b->tv_nsec;
}

static int older(const void *pa, const void *pb)
{
	const Entry *a = pa, *b = pb;
	if (a->used.tv_sec != b->used.tv_sec)
		return a->used.tv_sec < b->used.tv_sec ? -1 : 1;
	if (a->used.tv_nsec != b->used.tv_nsec)
		return a->used.tv_nsec < b->used.tv_nsec ? -1 : 1;
	return strcmp(a->name, b->name);
}

/* Remove entries of cache, least recently used first, until their files total at most limit
 * (0: no limit); never keep (the entry's name), never a tmp- folder, never an entry used since
 * this run began (another run's, built or loaded meanwhile: a build takes far longer than the
 * file system's clock lags), so that runs at once do not empty the cache of each other's.  An
 * entry used since it was counted (its key touched) stays; one that vanished (another run
 * pruned it) counts as gone.  Best effort: a failure leaves the cache larger, never broken. */
static void prune(const char *cache, const char *keep, uint64_t limit,
                  const struct timespec *began)
{
	DIR *d = opendir(cache);
	if (!d || !limit) {
		if (d)
			closedir(d);
		return;
	}
	Entry *es = NULL;
	size_t n = 0, cap = 0;
	uint64_t total = 0;
	struct dirent *e;
	char p[LOAD_FILE];
	struct stat st;
	while ((e = readdir(d))) {
		if (!entry_name(e->d_name) ||
		    snprintf(p, sizeof p, "%s/%s", cache, e->d_name) >= (int)sizeof p ||
		    lstat(p, &st) != 0 || !S_ISDIR(st.st_mode))
			continue;
		if (n == cap) {
			Entry *bigger = realloc(es, sizeof *es * (cap = cap ? 2 * cap : 64));
			if (!bigger)
				break;
			es = bigger;
		}
		Entry *en = &es[n];
		memcpy(en->name, e->d_name, 17);        /* 16 digits and the NUL: entry_name */
		if (entry_used(p, &en->used))
			continue;
		en->size = flat_size(p);
		total += en->size;
		n++;
	}
	closedir(d);
	if (total > limit && n > 1)
		qsort(es, n, sizeof *es, older);
	for (size_t i = 0; i < n && total > limit; i++) {
		struct timespec now;
		char aside[LOAD_DIR];
		if (!strcmp(es[i].name, keep) || !before(&es[i].used, began))
			continue;
		snprintf(p, sizeof p, "%s/%s", cache, es[i].name);
		if (entry_used(p, &now) == 0 && (now.tv_sec != es[i].used.tv_sec ||
		                                 now.tv_nsec != es[i].used.tv_nsec))
			continue;       /* used by another run meanwhile */
		snprintf(aside, sizeof aside, "%s/tmp-XXXXXX", cache);
		if (!mkdtemp(aside))
			break;
		if (rename(p, aside) == 0) {
			remove_flat(aside);
			total -= es[i].size;
		} else {
			int gone = errno == ENOENT;
			rmdir(aside);
			if (gone)
				total -= es[i].size;
		}
	}
	free(es);
}

/* The cache's size limit from EOMSIM_CACHE_SIZE: a whole number of bytes, or of K, M, G or T
 * (powers of 1024; "M", "MB" and "MiB" alike, in either case), 0 for no limit; unset:
 * 256 MiB.  0, or -1 with err naming the variable and the reason. */
static int cache_limit(uint64_t *limit, char *err, size_t errsize)
{
	const char *v = getenv(LOAD_SIZE_VAR), *c = v;
	uint64_t n = 0;
	int shift = 0;
	*limit = LOAD_SIZE_DEFAULT;
	if (!v)
		return 0;
	if (!isdigit((unsigned char)*c))
		goto bad;
	for (; isdigit((unsigned char)*c); c++) {
		if (n > (UINT64_MAX - 9) / 10)
			goto big;
		n = n * 10 + (uint64_t)(*c - '0');
	}
	if (*c) {
		const char *u = strchr("KMGT", toupper((unsigned char)*c));
		if (!u)
			goto bad;
		shift = 10 * (int)(u - "KMGT" + 1);
		c++;
		if (!strcasecmp(c, "iB") || !strcasecmp(c, "B"))
			c += strlen(c);
		if (*c)
			goto bad;
		if (n > UINT64_MAX >> shift)
			goto big;
	}
	*limit = n << shift;
	return 0;
bad:
	snprintf(err, errsize, "%s='%.64s' is not a size: a whole number of bytes, or of K, M, G "
	         "or T (256M, 1G), or 0 for no limit", LOAD_SIZE_VAR, v);
	return -1;
big:
	snprintf(err, errsize, "%s='%.64s' is too large: at most 16777215T", LOAD_SIZE_VAR, v);
	return -1;
}

/* Whether the opened fd may be trusted, as ssh trusts ~/.ssh: of the kind wanted (a folder or a
 * regular file), this user's own (the effective user's) and writable by no one else.  0, or -1
 * with why saying what shown (its path in messages) is instead. */
static int check_fd(int fd, int dir, const char *shown, char *why, size_t n)
{
	struct stat st;
	unsigned long me = (unsigned long)geteuid();
	if (fstat(fd, &st) != 0)
		snprintf(why, n, "cannot inspect '%s': %s", shown, strerror(errno));
	else if (dir ? !S_ISDIR(st.st_mode) : !S_ISREG(st.st_mode))
		snprintf(why, n, "'%s' is not a %s", shown, dir ? "folder" : "regular file");
	else if ((unsigned long)st.st_uid != me)
		snprintf(why, n, "'%s' belongs to uid %lu, not to this user (uid %lu)", shown,
		         (unsigned long)st.st_uid, me);
	else if (st.st_mode & (S_IWGRP | S_IWOTH))
		snprintf(why, n, "'%s' is writable by %s (mode %04lo)", shown,
		         !(st.st_mode & S_IWOTH) ? "its group"
		                                 : st.st_mode & S_IWGRP ? "group and others" : "others",
		         (unsigned long)(st.st_mode & 07777));
	else
		return 0;
	return -1;
}

/* name in the folder at, opened without following a link (a link is refused) and checked by
 * check_fd; its descriptor (close-on-exec), or -1 with why and errno (ENOENT: there is none,
 * EPERM: it failed the check). */
static int open_checked(int at, const char *name, int dir, const char *shown, char *why,
                        size_t n)
{
	int fd = openat(at, name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC |
	                          (dir ? O_DIRECTORY : O_NONBLOCK));
	if (fd < 0) {
		int e = errno;
		struct stat st;
		int link = e == ELOOP || (e == ENOTDIR && fstatat(at, name, &st, AT_SYMLINK_NOFOLLOW) == 0 &&
		                          S_ISLNK(st.st_mode));
		snprintf(why, n, "cannot open '%s': %s", shown,
		         link ? "it is a symbolic link" : strerror(e));
		errno = e;
		return -1;
	}
	if (check_fd(fd, dir, shown, why, n)) {
		close(fd);
		errno = EPERM;
		return -1;
	}
	return fd;
}

/* The cache folder, created (0700) and opened: $XDG_CACHE_HOME/eomgen (an absolute
 * XDG_CACHE_HOME only, as the XDG base directory specification says), else
 * $HOME/.cache/eomgen, its path in buf.  0 with *fd; 1 when it fails check_fd (why says how);
 * -1 with err when there is none. */
static int cache_open(char *buf, size_t n, int *fd, char *why, size_t whysize, char *err,
                      size_t errsize)
{
	const char *xdg = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
	int w;
	if (xdg && xdg[0] == '/')
		w = snprintf(buf, n, "%s/eomgen", xdg);
	else if (home && home[0] == '/')
		w = snprintf(buf, n, "%s/.cache/eomgen", home);
	else {
		snprintf(err, errsize, "no cache folder: neither XDG_CACHE_HOME nor HOME is an absolute "
		         "path (or run with --no-cache)");
		return -1;
	}
	if (w < 0 || (size_t)w >= n) {
		snprintf(err, errsize, "the cache folder's path is too long (or run with --no-cache)");
		return -1;
	}
	if (make_dirs(buf)) {
		snprintf(err, errsize, "cannot use '%s' as the cache folder: %s (or run with --no-cache)",
		         buf, strerror(errno));
		return -1;
	}
	*fd = open_checked(AT_FDCWD, buf, 1, buf, why, whysize);
	return *fd < 0 ? 1 : 0;
}

/* Everything the generated object depends on, as the text of the key file. */
static void make_key(Buf *key, const Buf *text, const char *tmpl, const char *inc,
                     const char *cc, const char *cflags)
{
	char p[LOAD_FILE];
	uint64_t ht = FNV_INIT;
	for (int i = 0; i < EMIT_TEMPLATES; i++) {
		snprintf(p, sizeof p, "%s/%s", tmpl, emit_template_names[i]);
		uint64_t h = hash_file(p);
		ht = fnv(ht, &h, sizeof h);
	}
	snprintf(p, sizeof p, "%s/eom.h", inc);
	buf_printf(key, "eomsim %s\nprogram %016llx\ntemplates %016llx\neom.h %016llx\n",
	           home_version, (unsigned long long)hash_file("/proc/self/exe"),
	           (unsigned long long)ht, (unsigned long long)hash_file(p));
	buf_printf(key, "cc %s\ncflags %s\nmodel %zu bytes\n", cc, cflags, text->len);
	buf_add(key, text->s, text->len);
}

/* ---- generation: the pipeline on a thread of its own ---- */

typedef struct {
	const char *shown;      /* the model's path in messages */
	const Buf *text;
	const char *outdir, *tmpldir;
	char name[256];         /* the model's name, on success */
	int status;
} GenJob;

static void generate(GenJob *j)
{
	static const RealType real_double = {"double", ""};
	EmitOpts eo = {j->outdir, j->tmpldir, &real_double, 0, ""};
	PipeOpts po = {.path = j->shown, .text = j->text->s, .len = j->text->len, .emit = &eo,
	               .registry = 1};
	Pipe p;
	util_time_limit(60);
	j->status = pipeline_run(&po, &p);
	util_time_limit(0);
	if (j->status)
		return;
	snprintf(j->name, sizeof j->name, "%s", p.m->name);
	engine_free();
}

static void *gen_thread(void *p)
{
	generate(p);
	return NULL;
}

/* The phases recurse as deep as the reader allows: a 1 GiB stack, as eomgen's main gives. */
static void generate_on_thread(GenJob *j)
{
	pthread_attr_t attr;
	pthread_t th;
	if (pthread_attr_init(&attr) || pthread_attr_setstacksize(&attr, (size_t)1 << 30) ||
	    pthread_create(&th, &attr, gen_thread, j) || pthread_join(th, NULL))
		generate(j);
	pthread_attr_destroy(&attr);
}

/* The file name of the folder at written whole (mode 0600) and flushed to the disk; 0, or -1
 * with errno. */
static int write_file(int at, const char *name, const char *s, size_t n)
{
	int fd = openat(at, name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
	if (fd < 0)
		return -1;
	size_t done = 0;
	while (done < n) {
		ssize_t w = write(fd, s + done, n - done);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0) {
			int e = errno;
			close(fd);
			errno = e;
			return -1;
		}
		done += (size_t)w;
	}
	if (fsync(fd) != 0) {
		int e = errno;
		close(fd);
		errno = e;
		return -1;
	}
	return close(fd);
}

/* The open object fd (shown: its path in messages) loaded by dlopen through /proc/self/fd/N,
 * that is the very file checked and hashed, never a name that could be swapped meanwhile; and
 * its one model found.  0, or -1 with err. */
static int load_fd(int fd, const char *shown, RtLoaded *out, char *err, size_t errsize)
{
	char p[64];
	snprintf(p, sizeof p, "/proc/self/fd/%d", fd);
	void *h = dlopen(p, RTLD_NOW | RTLD_LOCAL);
	if (!h) {
		snprintf(err, errsize, "cannot load the compiled model '%s': %s", shown, dlerror());
		return -1;
	}
	const RtModel *const *table = (const RtModel *const *)dlsym(h, "rt_models");
	if (!table || !table[0] || table[1]) {
		dlclose(h);
		snprintf(err, errsize, "'%s' does not hold the table of one model (rt_models)", shown);
		return -1;
	}
	out->handle = h;
	out->model = table[0];
	return 0;
}

/* A whole file into b (NUL-ended), at most limit bytes and one more; 0, or -1 with errno. */
static int read_fd(int fd, Buf *b, size_t limit)
{
	char chunk[4096];
	ssize_t n;
	while (b->len <= limit && (n = read(fd, chunk, sizeof chunk)) != 0) {
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0)
			return -1;
		buf_add(b, chunk, (size_t)n);
	}
	buf_add(b, "", 0);
	if (b->oom) {
		errno = ENOMEM;
		return -1;
	}
	return 0;
}

enum { ENTRY_MISS, ENTRY_HIT, ENTRY_UNSAFE };

/* The warning for a cache that fails check_fd (why: what and how); the run goes on uncached. */
static void warn_unsafe(const char *why, int quiet)
{
	if (!quiet)
		fprintf(stderr, "eomsim: warning: the compile cache is not used: %s; its folders and "
		        "files must be this user's own and writable by no one else, so this run "
		        "builds the model afresh, as --no-cache does\n", why);
}

/* The entry name of the cache folder root (shown: the entry's path in messages).  HIT: the
 * folder, its key and its model.so pass check_fd, the key is this key and then the SHA-256 of
 * the object's bytes, the object (read through the descriptor checked) has that hash and is
 * loaded from that descriptor.  MISS: there is no such entry, or it holds another key (rebuilt
 * silently) or an object that does not match or load (rebuilt, with a warning).  UNSAFE: the
 * entry, its key or its object fails check_fd: a warning, the entry is left as it is and the
 * run goes on uncached.  Nothing that fails a check is ever given to dlopen. */
static int use_entry(int root, const char *name, const char *shown, const Buf *key, int quiet,
                     RtLoaded *out)
{
	char p[LOAD_FILE], why[LOAD_FILE + 512], hex[65];
	int dir = -1, kfd = -1, ofd = -1, st = ENTRY_MISS;
	Buf have = {0};
	if ((dir = open_checked(root, name, 1, shown, why, sizeof why)) < 0) {
		st = errno == ENOENT ? ENTRY_MISS : ENTRY_UNSAFE;
		goto done;
	}
	snprintf(p, sizeof p, "%s/key", shown);
	if ((kfd = open_checked(dir, "key", 0, p, why, sizeof why)) < 0) {
		st = errno == ENOENT ? ENTRY_MISS : ENTRY_UNSAFE;
		goto done;
	}
	if (read_fd(kfd, &have, key->len + LOAD_SHA_LEN) || have.len != key->len + LOAD_SHA_LEN ||
	    memcmp(have.s, key->s, key->len) ||
	    strncmp(have.s + key->len, LOAD_SHA_LINE, sizeof LOAD_SHA_LINE - 1) ||
	    have.s[have.len - 1] != '\n')
		goto done;      /* another key: this entry is rebuilt, as stale */
	have.s[have.len - 1] = 0;
	snprintf(p, sizeof p, "%s/model.so", shown);
	if ((ofd = open_checked(dir, "model.so", 0, p, why, sizeof why)) < 0) {
		st = errno == ENOENT ? ENTRY_MISS : ENTRY_UNSAFE;
		goto done;
	}
	if (sha_fd(ofd, hex) || strcmp(hex, have.s + key->len + sizeof LOAD_SHA_LINE - 1)) {
		if (!quiet)
			fprintf(stderr, "eomsim: warning: '%s' does not match the SHA-256 its key "
			        "records: never loaded, the entry is built again\n", p);
		goto done;
	}
	if (load_fd(ofd, p, out, why, sizeof why)) {
		if (!quiet)
			fprintf(stderr, "eomsim: warning: %s; the entry is built again\n", why);
		goto done;
	}
	futimens(kfd, NULL);    /* used now: the last to be pruned */
	st = ENTRY_HIT;
done:
	if (st == ENTRY_UNSAFE)
		warn_unsafe(why, quiet);
	free(have.s);
	if (ofd >= 0)
		close(ofd);
	if (kfd >= 0)
		close(kfd);
	if (dir >= 0)
		close(dir);
	return st;
}

/* The words of s, split at white space (no quoting: a word never holds a space), added to the
 * NULL-ended vector a (n words, room for cap) as pointers into s, which is cut at each word's
 * end; 0, or -1 when out of memory. */
typedef struct {
	char **v;
	size_t n, cap;
} Words;

static int words_add(Words *a, char *w)
{
	if (a->n + 2 > a->cap) {
		size_t cap = a->cap ? 2 * a->cap : 32;
		char **v = realloc(a->v, cap * sizeof *v);
		if (!v)
			return -1;
		a->v = v;
		a->cap = cap;
	}
	a->v[a->n++] = w;
	a->v[a->n] = NULL;
	return 0;
}

static int words_split(Words *a, char *s)
{
	for (;;) {
		while (*s && isspace((unsigned char)*s))
			s++;
		if (!*s)
			return 0;
		if (words_add(a, s))
			return -1;
		while (*s && !isspace((unsigned char)*s))
			s++;
		if (*s)
			*s++ = 0;
	}
}

/* A started compiler: its process and the pipe on which exec's errno comes back. */
typedef struct {
	pid_t pid;
	int fd;
} Child;

/* Start the program argv[0] (found on PATH) on argv, no shell between: 0, or -1 with err. */
static int spawn(char *const *argv, Child *c, char *err, size_t errsize)
{
	int pfd[2], e;
	if (pipe(pfd) != 0) {
		snprintf(err, errsize, "cannot run the C compiler: %s", strerror(errno));
		return -1;
	}
	fcntl(pfd[0], F_SETFD, FD_CLOEXEC);
	fcntl(pfd[1], F_SETFD, FD_CLOEXEC);
	fflush(NULL);
	pid_t pid = fork();
	if (pid < 0) {
		e = errno;
		close(pfd[0]);
		close(pfd[1]);
		snprintf(err, errsize, "cannot run the C compiler: %s", strerror(e));
		return -1;
	}
	if (pid == 0) {
		close(pfd[0]);
		execvp(argv[0], argv);
		e = errno;
		if (write(pfd[1], &e, sizeof e) < 0)
			_exit(127);
		_exit(127);
	}
	close(pfd[1]);
	*c = (Child){pid, pfd[0]};
	return 0;
}

/* Wait for a started compiler: its wait status, or -1 with err when it could not be run. */
static int reap(Child c, const char *prog, char *err, size_t errsize)
{
	int e = 0, status;
	ssize_t n;
	while ((n = read(c.fd, &e, sizeof e)) < 0 && errno == EINTR)
		continue;
	close(c.fd);
	while (waitpid(c.pid, &status, 0) < 0)
		if (errno != EINTR) {
			snprintf(err, errsize, "cannot wait for the C compiler: %s", strerror(errno));
			return -1;
		}
	if (n == (ssize_t)sizeof e) {
		snprintf(err, errsize, "cannot run the C compiler '%s': %s", prog, strerror(e));
		return -1;
	}
	return status;
}

/* The compilers of the njobs (at most 8) argument vectors, at most at_once running together
 * (the machine's processors), started in order; after a failure no more are started, and
 * those running are waited for.  The wait status of the first that failed, else 0; -1 with err
 * when one could not be run. */
static int run_jobs(char **const *argv, int njobs, int at_once, char *err, size_t errsize)
{
	Child c[8];
	char why[1024];
	int next = 0, result = 0, failed = 0;
	at_once = at_once < 1 ? 1 : at_once;
	for (int k = 0; k < njobs && k < 8; k++) {
		while (!failed && next < njobs && next < 8 && next - k < at_once) {
			if (spawn(argv[next], &c[next], why, sizeof why)) {
				snprintf(err, errsize, "%s", why);
				result = -1;
				failed = 1;
				break;
			}
			next++;
		}
		if (k >= next)
			break;
		int st = reap(c[k], argv[k][0], why, sizeof why);
		if (failed)
			continue;
		if (st == -1) {
			snprintf(err, errsize, "%s", why);
			result = -1;
			failed = 1;
		} else if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
			result = st;
			failed = 1;
		}
	}
	return result;
}

/* Generate the model (its path in messages) and compile it into the empty folder dir (at: its
 * descriptor; shown: its own path, as the compiler is given it), then check the object (read
 * from at, whatever the path led the compiler to), make it writable by the user alone, and
 * write the key with the object's SHA-256: 0 with *obj the object's descriptor, or -1 (err
 * empty when the generator has spoken). */
static int build(int at, const char *dir, const char *shown, const char *model,
                 const Buf *text, const Buf *key, const char *tmpl, const char *inc,
                 const char *cc, const char *cflags, int quiet, char *name, size_t namesize,
                 int *obj, char *err, size_t errsize)
{
	GenJob j = {model, text, dir, tmpl, "", 0};
	/* quiet: the generator's warnings are held back, and shown only with its errors */
	int saved = -1, log = -1;
	*obj = -1;
	if (quiet &&
	    (log = openat(at, "generator.log", O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600)) >= 0) {
		fflush(stderr);
		saved = dup(2);
		if (saved < 0 || dup2(log, 2) < 0) {
			if (saved >= 0)
				close(saved);
			saved = -1;
		}
	}
	generate_on_thread(&j);
	if (saved >= 0) {
		fflush(stderr);
		dup2(saved, 2);
		close(saved);
	}
	if (log >= 0) {
		char chunk[4096];
		ssize_t n;
		if (j.status && lseek(log, 0, SEEK_SET) == 0)
			while ((n = read(log, chunk, sizeof chunk)) > 0)
				if (write(2, chunk, (size_t)n) != n)
					break;
		close(log);
		unlinkat(at, "generator.log", 0);
	}
	if (j.status) {
		err[0] = 0;
		return -1;
	}
	snprintf(name, namesize, "%s", j.name);

	/* cc and cflags split into words, then the fixed arguments: no shell ever sees them.  The
	 * four files compile to objects side by side, as many at once as there are processors (a
	 * big model's two method files take most of the time, about equally), then link. */
	static const char *const parts[] = {"eom_models", "_lagrange", "_tmt", "_model"};
	char files[5][LOAD_FILE], objs[4][LOAD_FILE], names[4][LOAD_FILE];
	char *ccw = strdup(cc), *flagw = strdup(cflags);
	Words base = {0}, w[5] = {{0}};
	int bad = !ccw || !flagw || words_split(&base, ccw), nocc = !bad && !base.n;
	bad = bad || words_split(&base, flagw);
	for (int k = 0; k < 4; k++) {
		snprintf(files[k], sizeof files[k], "%s/%s%s.c", shown, k ? j.name : "", parts[k]);
		snprintf(objs[k], sizeof objs[k], "%s/%s%s.o", shown, k ? j.name : "", parts[k]);
		snprintf(names[k], sizeof names[k], "%s%s.o", k ? j.name : "", parts[k]);
	}
	snprintf(files[4], sizeof files[4], "%s/model.so", shown);
	for (int k = 0; k < 5 && !bad; k++)
		for (size_t i = 0; !bad && i < base.n; i++)
			bad = words_add(&w[k], base.v[i]);
	for (int k = 0; k < 4 && !bad; k++) {
		char *fixed[] = {"-fPIC", "-I", (char *)inc, "-c", files[k], "-o", objs[k]};
		for (size_t i = 0; !bad && i < sizeof fixed / sizeof *fixed; i++)
			bad = words_add(&w[k], fixed[i]);
	}
	char *link[] = {"-fPIC", "-shared", "-o", files[4], objs[0], objs[1], objs[2], objs[3], "-lm"};
	for (size_t i = 0; !bad && i < sizeof link / sizeof *link; i++)
		bad = words_add(&w[4], link[i]);
	int st = -1;
	if (bad) {
		snprintf(err, errsize, "out of memory");
	} else if (nocc) {
		snprintf(err, errsize, "--cc: no compiler named (it is empty)");
	} else {
		long cpus = sysconf(_SC_NPROCESSORS_ONLN);
		char **const compile[4] = {w[0].v, w[1].v, w[2].v, w[3].v};
		st = run_jobs(compile, 4, cpus > 0 ? (int)cpus : 1, err, errsize);
		if (st == 0)
			st = run_jobs(&w[4].v, 1, 1, err, errsize);
		/* the objects are in model.so now (or of no use): the entry keeps the C and it */
		for (int k = 0; k < 4; k++)
			unlinkat(at, names[k], 0);
	}
	for (int k = 0; k < 5; k++)
		free(w[k].v);
	free(base.v);
	free(ccw);
	free(flagw);
	if (st == -1)
		return -1;
	if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
		char how[128];
		if (WIFSIGNALED(st))
			snprintf(how, sizeof how, "was killed by signal %d (%s)", WTERMSIG(st),
			         strsignal(WTERMSIG(st)));
		else
			snprintf(how, sizeof how, "exited with status %d", WEXITSTATUS(st));
		snprintf(err, errsize, "the C compiler (%s %s) %s on model '%s'; its C is in %s", cc,
		         cflags, how, j.name, shown);
		return -1;
	}

	char p[LOAD_FILE], why[LOAD_FILE + 256], hex[65];
	struct stat ost;
	snprintf(p, sizeof p, "%s/model.so", shown);
	int fd = openat(at, "model.so", O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
	if (fd < 0 || fstat(fd, &ost) != 0 || !S_ISREG(ost.st_mode)) {
		snprintf(err, errsize, "the C compiler (%s %s) succeeded on model '%s' but made no "
		         "loadable object '%s' (%s): its --cc and --cflags must compile and link a "
		         "shared object; its C is in %s", cc, cflags, j.name, p,
		         fd < 0 ? strerror(errno) : "not a regular file", shown);
		if (fd >= 0)
			close(fd);
		return -1;
	}
	Buf full = {0};
	buf_add(&full, key->s, key->len);
	if (fchmod(fd, ost.st_mode & 0755) || check_fd(fd, 0, p, why, sizeof why) || fsync(fd) ||
	    sha_fd(fd, hex)) {
		snprintf(err, errsize, "cannot use the compiled model '%s': %s", p,
		         why[0] ? why : strerror(errno));
	} else {
		buf_printf(&full, "%s%s\n", LOAD_SHA_LINE, hex);
		if (full.oom)
			snprintf(err, errsize, "out of memory");
		else if (write_file(at, "key", full.s, full.len))
			snprintf(err, errsize, "cannot write the cache entry's key in '%s': %s", shown,
			         strerror(errno));
		else
			*obj = fd;
	}
	free(full.s);
	if (*obj < 0) {
		close(fd);
		return -1;
	}
	return 0;
}

int rt_load(const char *path, const RtLoadOpts *o, RtLoaded *out, char *err, size_t errsize)
{
	const char *cc = o->cc ? o->cc : "cc", *cflags = o->cflags ? o->cflags : "-O2";
	const char *shown = strcmp(path, "-") ? path : "<stdin>";
	char tmplbuf[LOAD_PATH], incbuf[LOAD_PATH], shown_cache[LOAD_PATH], cache[64];
	char entry[LOAD_DIR], shown_entry[LOAD_DIR], tmp[LOAD_DIR], shown_tmp[LOAD_DIR];
	char name[256], hname[17], why[LOAD_FILE + 512];
	uint64_t limit = 0;
	const char *tmpl = home_templates(tmplbuf, sizeof tmplbuf);
	const char *inc = home_dir(incbuf, sizeof incbuf, "include", "eom.h", EOMRT_INCLUDE);
	Buf text = {0}, key = {0};
	int st = -1, cached = !o->no_cache, root = -1, at = -1, obj = -1;
	struct timespec t0, t1, began;
	clock_gettime(CLOCK_MONOTONIC, &t0);
	clock_gettime(CLOCK_REALTIME, &began);
	memset(out, 0, sizeof *out);
	err[0] = 0;

	if (strcmp(path, "-") ? read_path(path, &text, LOAD_MAX_MODEL)
	                      : read_all(stdin, &text, LOAD_MAX_MODEL)) {
		snprintf(err, errsize, "cannot read the model '%s': %s", shown, strerror(errno));
		goto done;
	}
	make_key(&key, &text, tmpl, inc, cc, cflags);
	if (key.oom) {
		snprintf(err, errsize, "out of memory");
		goto done;
	}
	snprintf(hname, sizeof hname, "%016llx",
	         (unsigned long long)fnv(FNV_INIT, key.s, key.len));
	if (cached) {
		int c = cache_limit(&limit, err, errsize) ? -1
		        : cache_open(shown_cache, sizeof shown_cache, &root, why, sizeof why, err,
		                     errsize);
		if (c < 0)
			goto done;
		if (c > 0) {
			warn_unsafe(why, o->quiet);
			cached = 0;
		}
	}
	if (cached) {
		/* every path below the cache goes through the folder checked, never its name again */
		snprintf(cache, sizeof cache, "/proc/self/fd/%d", root);
		snprintf(entry, sizeof entry, "%s/%s", cache, hname);
		snprintf(shown_entry, sizeof shown_entry, "%s/%s", shown_cache, hname);
		int u = use_entry(root, hname, shown_entry, &key, o->quiet, out);
		if (u == ENTRY_HIT) {
			st = 0;
			goto done;
		}
		cached = u == ENTRY_MISS;
	}
	if (cached) {
		sweep_stale(cache);
		snprintf(tmp, sizeof tmp, "%s/tmp-XXXXXX", cache);
	} else {
		const char *t = getenv("TMPDIR");
		snprintf(tmp, sizeof tmp, "%s/eomsim-XXXXXX", t && t[0] == '/' ? t : "/tmp");
	}
	if (!mkdtemp(tmp)) {
		snprintf(err, errsize, "cannot make a folder '%s' for the generated model: %s",
		         cached ? shown_cache : tmp, strerror(errno));
		goto done;
	}
	if (cached)
		snprintf(shown_tmp, sizeof shown_tmp, "%s%s", shown_cache, tmp + strlen(cache));
	else
		snprintf(shown_tmp, sizeof shown_tmp, "%s", tmp);
	if ((at = open_checked(AT_FDCWD, tmp, 1, shown_tmp, why, sizeof why)) < 0) {
		snprintf(err, errsize, "cannot build the model in '%s': %s", shown_tmp, why);
		goto done;
	}
	if (build(at, tmp, shown_tmp, shown, &text, &key, tmpl, inc, cc, cflags, o->quiet, name,
	          sizeof name, &obj, err, errsize)) {
		if (!err[0])
			remove_flat(tmp);  /* the generator failed: nothing worth keeping */
		goto done;
	}
	out->generated = 1;
	/* loaded before it is moved into place, where another run may prune it at once */
	snprintf(why, sizeof why, "%s/model.so", shown_tmp);
	if (load_fd(obj, why, out, err, errsize)) {
		size_t n = strlen(err);
		snprintf(err + n, errsize - n, ": the compiler's --cc and --cflags must make a shared "
		         "object; its C is in %s", shown_tmp);
		goto done;      /* its C is kept, as when the compiler fails */
	}
	st = 0;
	const char *from = tmp;
	if (cached) {
		/* an entry that failed use_entry (another key, a broken object) is moved aside */
		char old[LOAD_DIR];
		snprintf(old, sizeof old, "%s/tmp-XXXXXX", cache);
		if (access(entry, F_OK) == 0 && mkdtemp(old)) {
			if (rename(entry, old) == 0)
				remove_flat(old);
			else
				rmdir(old);
		}
		if (rename(tmp, entry) == 0)
			from = entry;   /* else another run put its own there first: ours is used once */
		prune(cache, hname, limit, &began);
	}
	if (from == tmp)
		remove_flat(tmp);
	clock_gettime(CLOCK_MONOTONIC, &t1);
	if (!o->quiet)
		printf("eomsim: generated and compiled model %s in %.2f s%s%s\n", name,
		       (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec),
		       from == entry ? ", cached in " : "", from == entry ? shown_entry : "");
done:
	if (obj >= 0)
		close(obj);
	if (at >= 0)
		close(at);
	if (root >= 0)
		close(root);
	free(text.s);
	free(key.s);
	return st;
}

void rt_unload(RtLoaded *l)
{
	if (l->handle)
		dlclose(l->handle);
	l->handle = NULL;
	l->model = NULL;
}
