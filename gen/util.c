/*
 * util.c: the arena every phase allocates from, diagnostics that point at the model text, growing
 * strings, and output files that appear only when the whole model succeeded.
 */
#include "eomgen.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* ---- arena ---- */

typedef struct Chunk Chunk;
struct Chunk {
	Chunk *next;
	size_t used, cap;
	max_align_t data[];
};

static Chunk *chunks;
static size_t total_used;
size_t util_max_memory = (size_t)3 << 30;

void *arena_alloc(size_t size)
{
	size = (size + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
	if (!chunks || chunks->cap - chunks->used < size) {
		size_t cap = size > (1u << 20) ? size : (1u << 20);
		if (total_used + cap > util_max_memory)
			fatal("model too large: the derivation needs more than %zu MiB (the limit)",
			      util_max_memory >> 20);
		Chunk *c = malloc(sizeof(Chunk) + cap);
		if (!c)
			fatal("out of memory (%zu bytes in use)", total_used);
		c->next = chunks;
		c->used = 0;
		c->cap = cap;
		chunks = c;
	}
	void *p = (char *)chunks->data + chunks->used;
	chunks->used += size;
	total_used += size;
	memset(p, 0, size);
	return p;
}

char *arena_strndup(const char *s, size_t n)
{
	char *d = arena_alloc(n + 1);
	memcpy(d, s, n);
	d[n] = 0;
	return d;
}

void arena_free_all(void)
{
	while (chunks) {
		Chunk *next = chunks->next;
		free(chunks);
		chunks = next;
	}
	total_used = 0;
}

size_t arena_used(void)
{
	return total_used;
}

/* ---- diagnostics ---- */

Loc util_blame;
jmp_buf *util_on_error;

static void show_line(FILE *f, Loc loc)
{
	if (!loc.src || loc.line <= 0)
		return;
	const char *p = loc.src->text, *end = p + loc.src->len;
	for (int l = 1; l < loc.line && p < end; p++)
		if (*p == '\n')
			l++;
	if (p == end)
		return;
	const char *e = p;
	while (e < end && *e != '\n')
		e++;
	/* Show the line only where it is text: a diagnostic must not copy raw bytes to a terminal. */
	fputs("  ", f);
	int shown = 0;
	for (const char *c = p; c < e && shown < 160; c++, shown++)
		fputc((*c == '\t' || (*c >= 32 && *c < 127)) ? *c : '?', f);
	fputc('\n', f);
	if (loc.col > 0 && loc.col <= shown + 1) {
		fputs("  ", f);
		for (int i = 1; i < loc.col; i++)
			fputc(p[i - 1] == '\t' ? '\t' : ' ', f);
		fputs("^\n", f);
	}
}

/* Temporary output files not yet renamed into place: removed when the program stops on an error,
 * so that a failing run leaves the output folder as it was. */
#define MAX_STAGED 64
static const char *staged[MAX_STAGED];
static int nstaged;

/* The time limit: SIGALRM ends the run from a signal handler, so only async-signal-safe calls. */
static void out_of_time(int sig)
{
	(void)sig;
	static const char msg[] = "eomgen: error: the model took longer than the time limit "
	                          "(--time-limit SECONDS)\n";
	for (int i = 0; i < nstaged; i++)
		unlink(staged[i]);
	if (write(2, msg, sizeof msg - 1) < 0)
		_exit(1);
	_exit(1);
}

void util_time_limit(unsigned seconds)
{
	signal(SIGALRM, out_of_time);
	alarm(seconds);
}

static NORETURN void stop(void)
{
	for (int i = 0; i < nstaged; i++)
		remove(staged[i]);
	nstaged = 0;
	util_flush_warnings();
	if (util_on_error)
		longjmp(*util_on_error, 1);
	exit(1);
}

int util_quiet;

static void vdiag(FILE *f, Loc loc, const char *kind, const char *fmt, va_list ap)
{
	if (util_quiet)
		return;
	if (loc.src && loc.line > 0 && loc.col > 0)
		fprintf(f, "%s:%d:%d: %s: ", loc.src->file, loc.line, loc.col, kind);
	else if (loc.src && loc.line > 0)
		fprintf(f, "%s:%d: %s: ", loc.src->file, loc.line, kind);
	else if (loc.src)
		fprintf(f, "%s: %s: ", loc.src->file, kind);
	else
		fprintf(f, "eomgen: %s: ", kind);
	vfprintf(f, fmt, ap);
	fputc('\n', f);
	show_line(f, loc);
}

/* Warnings wait until the run ends, so that an error is always the first line of stderr. */
static FILE *warnings;

void util_flush_warnings(void)
{
	if (!warnings)
		return;
	rewind(warnings);
	char buf[4096];
	size_t n;
	while ((n = fread(buf, 1, sizeof buf, warnings)) > 0)
		fwrite(buf, 1, n, stderr);
	fclose(warnings);
	warnings = NULL;
}

void fatal_at(Loc loc, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vdiag(stderr, loc, "error", fmt, ap);
	va_end(ap);
	stop();
}

void warn_at(Loc loc, const char *fmt, ...)
{
	if (!warnings)
		warnings = tmpfile();
	va_list ap;
	va_start(ap, fmt);
	vdiag(warnings ? warnings : stderr, loc, "warning", fmt, ap);
	va_end(ap);
}

void fatal(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vdiag(stderr, util_blame, "error", fmt, ap);
	va_end(ap);
	stop();
}

/* ---- a map from 64-bit keys to pointers (open addressing), for interning and caches ---- */

static uint32_t hash64(uint64_t k)
{
	k ^= k >> 33;
	k *= 0xff51afd7ed558ccdull;
	k ^= k >> 33;
	k *= 0xc4ceb9fe1a85ec53ull;
	k ^= k >> 33;
	return (uint32_t)k;
}

void map_clear(Map *m)
{
	free(m->key);
	free(m->val);
	memset(m, 0, sizeof *m);
}

static void map_grow(Map *m)
{
	uint32_t ncap = m->cap ? m->cap * 2 : 1u << 12;
	uint64_t *nk = calloc(ncap, sizeof *nk);
	void **nv = calloc(ncap, sizeof *nv);
	if (!nk || !nv)
		fatal("out of memory");
	for (uint32_t i = 0; i < m->cap; i++) {
		if (!m->val[i])
			continue;
		uint32_t j = hash64(m->key[i]) & (ncap - 1);
		while (nv[j])
			j = (j + 1) & (ncap - 1);
		nk[j] = m->key[i];
		nv[j] = m->val[i];
	}
	free(m->key);
	free(m->val);
	m->key = nk;
	m->val = nv;
	m->cap = ncap;
}

void *map_get(const Map *m, uint64_t key)
{
	if (!m->cap)
		return NULL;
	for (uint32_t i = hash64(key) & (m->cap - 1); m->val[i]; i = (i + 1) & (m->cap - 1))
		if (m->key[i] == key)
			return m->val[i];
	return NULL;
}

void map_put(Map *m, uint64_t key, void *val)
{
	if ((m->count + 1) * 2 > m->cap)
		map_grow(m);
	uint32_t i = hash64(key) & (m->cap - 1);
	while (m->val[i] && m->key[i] != key)
		i = (i + 1) & (m->cap - 1);
	if (!m->val[i])
		m->count++;
	m->key[i] = key;
	m->val[i] = val;
}

/* ---- strings ---- */

static void str_reserve(Str *s, size_t extra)
{
	if (s->len + extra + 1 <= s->cap)
		return;
	size_t cap = s->cap ? s->cap : 256;
	while (cap < s->len + extra + 1)
		cap *= 2;
	char *b = arena_alloc(cap);
	if (s->len)
		memcpy(b, s->buf, s->len);
	s->buf = b;
	s->cap = cap;
}

void str_putc(Str *s, char c)
{
	str_reserve(s, 1);
	s->buf[s->len++] = c;
	s->buf[s->len] = 0;
}

void str_puts(Str *s, const char *t)
{
	size_t n = strlen(t);
	str_reserve(s, n);
	memcpy(s->buf + s->len, t, n + 1);
	s->len += n;
}

void str_printf(Str *s, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	str_reserve(s, (size_t)n);
	va_start(ap, fmt);
	vsnprintf(s->buf + s->len, (size_t)n + 1, fmt, ap);
	va_end(ap);
	s->len += (size_t)n;
}

/* The shortest literal that reads back as v (as a float when single), with a decimal point or
 * an exponent so that C reads it as floating: 0.05, 10.0, 1e-20, 0.083333333333333329.  This is
 * the one check of every constant the generator prints: finite, within the range of the real
 * type (FLT_MAX, 0x1.fffffep127), and zero or normal (FLT_MIN 0x1p-126, DBL_MIN 0x1p-1022), so
 * that it neither fails to compile nor silently turns to zero; an error blames util_blame. */
void str_real(Str *s, double v, int single)
{
	const char *type = single ? "float" : "double";
	if (isnan(v))
		fatal("the constant in the generated code is not a number (NaN)");
	if (isinf(v))
		fatal("the constant in the generated code is %sinfinite", v < 0 ? "minus " : "");
	if (single && fabs(v) > 0x1.fffffep127)
		fatal("the constant %.17g in the generated code is out of the range of float "
		      "(at most 3.40282347e+38)", v);
	if (v != 0 && fabs(v) < (single ? 0x1p-126 : 0x1p-1022))
		fatal("the constant %.17g in the generated code is below the smallest normal %s (%s)",
		      v, type, single ? "1.17549435e-38" : "2.2250738585072014e-308");
	char buf[48];
	if (fabs(v) < 1e15 && v == (double)(long long)v) {
		snprintf(buf, sizeof buf, "%.1f", v);
	} else {
		for (int prec = 1; prec <= 17; prec++) {
			snprintf(buf, sizeof buf, "%.*g", prec, v);
			double back = strtod(buf, NULL);
			if (single ? (float)back == (float)v : back == v)
				break;
		}
		if (!strpbrk(buf, ".eEn"))
			strcat(buf, ".0");
	}
	str_puts(s, buf);
	if (single)
		str_putc(s, 'f');
}

/* ---- files ---- */

char *read_file(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	Str s = {0};
	char buf[65536];
	size_t n;
	while ((n = fread(buf, 1, sizeof buf, f)) > 0) {
		str_reserve(&s, n);
		memcpy(s.buf + s.len, buf, n);
		s.len += n;
	}
	int bad = ferror(f);
	fclose(f);
	if (bad)
		return NULL;
	str_reserve(&s, 0);
	s.buf[s.len] = 0;
	*len = s.len;
	return s.buf;
}

/* Write content to a temporary file beside its final place; out_commit renames them all. */
void out_stage(PendingFile *pf, const char *dir, const char *name, const Str *content)
{
	Str fin = {0}, tmp = {0};
	str_printf(&fin, "%s/%s", dir, name);
	str_printf(&tmp, "%s/.%s.tmp%ld", dir, name, (long)getpid());
	pf->final_path = fin.buf;
	pf->tmp_path = tmp.buf;
	if (nstaged == MAX_STAGED)
		fatal("more than %d output files at once", MAX_STAGED);
	staged[nstaged++] = tmp.buf;
	FILE *f = fopen(tmp.buf, "wb");
	if (!f)
		fatal("cannot write '%s': %s", fin.buf, strerror(errno));
	size_t n = content->len ? fwrite(content->buf, 1, content->len, f) : 0;
	if (n != content->len || fclose(f) != 0) {
		remove(tmp.buf);
		fatal("cannot write '%s': %s", fin.buf, strerror(errno));
	}
}

void out_commit(PendingFile *pf, int n)
{
	for (int i = 0; i < n; i++)
		if (rename(pf[i].tmp_path, pf[i].final_path) != 0) {
			int err = errno;
			out_discard(pf + i, n - i);
			fatal("cannot rename '%s' to '%s': %s", pf[i].tmp_path, pf[i].final_path,
			      strerror(err));
		}
	nstaged = 0;
}

void out_discard(PendingFile *pf, int n)
{
	for (int i = 0; i < n; i++)
		remove(pf[i].tmp_path);
	nstaged = 0;
}
