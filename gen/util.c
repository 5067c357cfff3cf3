/*
 * util.c: the memory, diagnostics and strings every phase uses.
 *
 * Requires: nothing of the generator.  Produces: the arena (everything a model needs, freed once),
 * the side arena (what a phase may drop whole), the scratch arena (temporaries of a phase, released
 * in LIFO order, and all at once by the pipeline when an error jumps back), all three on blocks of
 * huge pages kept for reuse, and the tables probed at random (util_table_get); the error context
 * (which model text is being worked on), diagnostics that point at the model text, the time limit,
 * growing strings and the map of 64-bit keys.  Breaks: an error longjmps to util_on_error, past
 * every frame between; nothing a frame malloc'ed may be live then (the memory rule).  The jumper
 * cleans up: the pipeline's frame discards the output staged so far (stage.c) and frees the engine.
 */
#define _DEFAULT_SOURCE     /* MAP_ANONYMOUS, MADV_HUGEPAGE */
#include "eomgen.h"

#include <assert.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

/* ---- pages ---- */

/* The arenas' memory comes in blocks of BLOCK bytes (a larger request: a multiple of HUGE) from
 * mmap, aligned to and advised for huge pages, and a block given back is kept for the next
 * request rather than returned to the system.  A big model's phases free and take again
 * hundreds of megabytes, which came back page by page, faulted in again; and its expressions are
 * walked at random, where 4 KiB pages miss the TLB at almost every step (a 100-link chain on
 * huge pages: a fifth less time).  Clean blocks are all zeros (the arena's promise); dirty ones
 * held scratch.  A larger block goes back to the system (huge pages make its faults few), and
 * so do all of them when the arena is freed (block_free_all). */
#define HUGE ((size_t)2 << 20)
#define BLOCK ((size_t)8 << 20)

typedef struct Block Block;
struct Block {
	Block *next;
	size_t size;
};

static Block *clean, *dirty;

static void *block_map(size_t size)
{
	char *p = mmap(NULL, size + HUGE, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
	if (p == MAP_FAILED)
		return NULL;
	size_t head = (HUGE - (uintptr_t)p % HUGE) % HUGE;
	if (head)
		munmap(p, head);
	if (HUGE - head)
		munmap(p + head + size, HUGE - head);
#ifdef MADV_HUGEPAGE
	madvise(p + head, size, MADV_HUGEPAGE);
#endif
	return p + head;
}

/* A block of at least size bytes (*got: how many), zeroed where zero is set; NULL when the system
 * has none. */
static void *block_get(size_t size, int zero, size_t *got)
{
	size = size <= BLOCK ? BLOCK : (size + HUGE - 1) / HUGE * HUGE;
	*got = size;
	Block **lists[2] = {zero ? &clean : &dirty, zero ? &dirty : &clean};
	for (int l = 0; l < 2 && size == BLOCK; l++)
		if (*lists[l]) {
			Block *f = *lists[l];
			*lists[l] = f->next;
			if (zero)
				memset(f, 0, l ? size : sizeof *f);
			return f;
		}
	return block_map(size);
}

/* Give a block back; used: how many of its bytes were written (a clean one is zeroed there). */
static void block_put(void *p, size_t size, size_t used, int zero)
{
	if (size != BLOCK) {
		munmap(p, size);
		return;
	}
	if (zero)
		memset(p, 0, used);
	Block *b = p;
	b->size = size;
	b->next = zero ? clean : dirty;
	*(zero ? &clean : &dirty) = b;
}

static void block_free_all(void)
{
	for (Block **l = &clean; l != NULL; l = l == &clean ? &dirty : NULL)
		while (*l) {
			Block *next = (*l)->next;
			munmap(*l, (*l)->size);
			*l = next;
		}
}

/* ---- arenas ---- */

typedef struct Chunk Chunk;
struct Chunk {
	Chunk *next;
	size_t used, cap, size;     /* size: the block's */
	max_align_t data[];
};

/* A bump allocator freed whole: the arena holds everything a model needs until the engine is
 * freed; the side arena what a phase may drop at once (canon.c's polynomials). */
typedef struct {
	Chunk *chunks;
	size_t used;
} Region;

static Region main_arena, side_arena;
static size_t scratch_total;    /* bytes held by scratch chunks, for the memory limit */
static size_t table_total;      /* bytes of the modules' malloc'ed tables (util_tables) */
size_t util_max_memory = (size_t)3 << 30;

static void within_limit(size_t more)
{
	if (main_arena.used + side_arena.used + scratch_total + table_total + more > util_max_memory)
		fatal("model too large: the derivation needs more than %zu MiB (the limit)",
		      util_max_memory >> 20);
}

void util_tables(size_t old, size_t size)
{
	if (size > old)
		within_limit(size - old);
	table_total = table_total - old + size;
}

static void *region_alloc(Region *r, size_t size)
{
	size = (size + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
	util_poll();
	if (!r->chunks || r->chunks->cap - r->chunks->used < size) {
		within_limit(size + sizeof(Chunk));
		/* a clean block: the allocations need no memset of their own */
		size_t got;
		Chunk *c = block_get(sizeof(Chunk) + size, 1, &got);
		if (!c)
			fatal("out of memory (%zu bytes in use)", main_arena.used + side_arena.used);
		c->next = r->chunks;
		c->used = 0;
		c->size = got;
		c->cap = got - sizeof(Chunk);
		r->chunks = c;
	}
	void *p = (char *)r->chunks->data + r->chunks->used;
	r->chunks->used += size;
	r->used += size;
	return p;
}

static void region_free(Region *r)
{
	while (r->chunks) {
		Chunk *next = r->chunks->next;
		block_put(r->chunks, r->chunks->size, sizeof(Chunk) + r->chunks->used, 1);
		r->chunks = next;
	}
	r->used = 0;
}

void *arena_alloc(size_t size)
{
	return region_alloc(&main_arena, size);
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
	region_free(&main_arena);
	region_free(&side_arena);
	block_free_all();
}

size_t arena_used(void)
{
	return main_arena.used + side_arena.used;
}

void *side_alloc(size_t size)
{
	return region_alloc(&side_arena, size);
}

void side_free_all(void)
{
	region_free(&side_arena);
}

/* ---- scratch: temporaries, released to a mark ---- */

typedef struct ScratchChunk ScratchChunk;
struct ScratchChunk {
	ScratchChunk *prev;
	size_t start;       /* the scratch offset of data[0] */
	size_t used, cap, size;     /* size: the block's */
	max_align_t data[];
};

static ScratchChunk *scratch_top;

static size_t align_up(size_t n)
{
	return (n + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
}

size_t scratch_mark(void)
{
	return scratch_top ? scratch_top->start + scratch_top->used : 0;
}

void *scratch_alloc(size_t size)
{
	void *p = scratch_alloc_raw(size);
	memset(p, 0, size ? size : 1);
	return p;
}

void *scratch_alloc_raw(size_t size)
{
	size = align_up(size ? size : 1);
	util_poll();
	ScratchChunk *c = scratch_top;
	if (!c || c->cap - c->used < size) {
		within_limit(size + sizeof(ScratchChunk));
		size_t got;
		ScratchChunk *n = block_get(sizeof(ScratchChunk) + size, 0, &got);
		if (!n)
			fatal("out of memory (%zu bytes in use)",
			      main_arena.used + side_arena.used + scratch_total);
		n->prev = c;
		n->start = scratch_mark();
		n->used = 0;
		n->size = got;
		n->cap = got - sizeof(ScratchChunk);
		scratch_total += n->cap;
		scratch_top = c = n;
	}
	void *p = (char *)c->data + c->used;
	c->used += size;
	return p;
}

void *scratch_grow(void *p, size_t old, size_t size)
{
	ScratchChunk *c = scratch_top;
	size_t a = align_up(old);
	if (p && c && (char *)p + a == (char *)c->data + c->used &&
	    c->cap - (c->used - a) >= align_up(size)) {
		c->used = c->used - a + align_up(size);
		if (size > old)
			memset((char *)p + old, 0, size - old);
		return p;
	}
	void *q = scratch_alloc(size);
	if (p && old)
		memcpy(q, p, old < size ? old : size);
	return q;
}

void scratch_release(size_t mark)
{
	while (scratch_top && scratch_top->start >= mark && scratch_top->prev) {
		ScratchChunk *prev = scratch_top->prev;
		scratch_total -= scratch_top->cap;
		block_put(scratch_top, scratch_top->size, 0, 0);
		scratch_top = prev;
	}
	if (scratch_top)
		scratch_top->used = mark > scratch_top->start ? mark - scratch_top->start : 0;
}

void scratch_free_all(void)
{
	while (scratch_top) {
		ScratchChunk *prev = scratch_top->prev;
		block_put(scratch_top, scratch_top->size, 0, 0);
		scratch_top = prev;
	}
	scratch_total = 0;
}

/* ---- diagnostics ---- */

jmp_buf *util_on_error;

/* The model text the running phase works on: errors raised deep inside the engine (coefficient
 * overflow, limits) point here. */
static Loc context;

Loc ctx_enter(Loc at)
{
	Loc prev = context;
	context = at;
	return prev;
}

void ctx_leave(Loc prev)
{
	context = prev;
}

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

/* The time limit.  SIGALRM only sets a flag; the engine polls it wherever it allocates, so the
 * error takes the ordinary path (message, staged files removed, jump back).  A second alarm a
 * few seconds later ends a run that does not poll, from the handler, with async-signal-safe
 * calls only. */
static volatile sig_atomic_t out_of_time;
static unsigned time_limit;

static void on_alarm(int sig)
{
	(void)sig;
	if (!out_of_time) {
		out_of_time = 1;
		alarm(5);
		return;
	}
	static const char msg[] = "eomgen: error: the model took longer than the time limit "
	                          "(--time-limit SECONDS)\n";
	if (write(2, msg, sizeof msg - 1) < 0)
		_exit(1);
	/* SIGTERM's handler (outset.c) removes the staged temporaries, then ends the program. */
	raise(SIGTERM);
	_exit(1);
}

void util_time_limit(unsigned seconds)
{
	time_limit = seconds;
	out_of_time = 0;
	signal(SIGALRM, on_alarm);
	alarm(seconds);
}

void util_poll(void)
{
	if (out_of_time) {
		out_of_time = 0;
		alarm(0);
		fatal_at((Loc){0}, "the model took longer than the time limit of %u s "
		         "(--time-limit SECONDS)", time_limit);
	}
}

static int error_status;    /* 1 for the model's errors, 2 for usage errors */

int util_error_status(void)
{
	return error_status;
}

static NORETURN void stop(void)
{
	util_flush_warnings();
	/* Errors return to the pipeline (or a test's handler), which frees what the model held. */
	assert(util_on_error);
	longjmp(*util_on_error, 1);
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
	error_status = 1;
	stop();
}

void fatal_usage(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	if (!util_quiet) {
		fputs("eomgen: ", stderr);
		vfprintf(stderr, fmt, ap);
		fputc('\n', stderr);
	}
	va_end(ap);
	error_status = 2;
	stop();
}

FILE *util_deferred(void)
{
	if (!warnings)
		warnings = tmpfile();
	return warnings ? warnings : stderr;
}

void warn_at(Loc loc, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vdiag(util_deferred(), loc, "warning", fmt, ap);
	va_end(ap);
}

void fatal(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vdiag(stderr, context, "error", fmt, ap);
	va_end(ap);
	error_status = 1;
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

/* A table probed at random (a map's, the node table, a memo by node id), zeroed: past a huge
 * page, on huge pages of its own (block_map). */
void *util_table_get(size_t bytes)
{
	return bytes >= HUGE ? block_map((bytes + HUGE - 1) / HUGE * HUGE) : calloc(1, bytes);
}

void util_table_put(void *p, size_t bytes)
{
	if (p && bytes >= HUGE)
		munmap(p, (bytes + HUGE - 1) / HUGE * HUGE);
	else
		free(p);
}

void map_clear(Map *m)
{
	int in_scratch = m->in_scratch;
	if (!in_scratch)
		util_table_put(m->slot, sizeof *m->slot * m->cap);
	memset(m, 0, sizeof *m);
	m->in_scratch = in_scratch;
}

static void map_grow(Map *m)
{
	uint32_t ncap = m->cap ? m->cap * 2 : 1u << 12;
	MapSlot *ns = m->in_scratch ? scratch_alloc(ncap * sizeof *ns) : util_table_get(ncap * sizeof *ns);
	if (!ns)
		fatal("out of memory");
	for (uint32_t i = 0; i < m->cap; i++) {
		if (!m->slot[i].val)
			continue;
		uint32_t j = hash64(m->slot[i].key) & (ncap - 1);
		while (ns[j].val)
			j = (j + 1) & (ncap - 1);
		ns[j] = m->slot[i];
	}
	if (!m->in_scratch)
		util_table_put(m->slot, sizeof *m->slot * m->cap);
	m->slot = ns;
	m->cap = ncap;
}

void *map_get(const Map *m, uint64_t key)
{
	if (!m->cap)
		return NULL;
	for (uint32_t i = hash64(key) & (m->cap - 1); m->slot[i].val; i = (i + 1) & (m->cap - 1))
		if (m->slot[i].key == key)
			return m->slot[i].val;
	return NULL;
}

void map_put(Map *m, uint64_t key, void *val)
{
	if ((m->count + 1) * 2 > m->cap)
		map_grow(m);
	uint32_t i = hash64(key) & (m->cap - 1);
	while (m->slot[i].val && m->slot[i].key != key)
		i = (i + 1) & (m->cap - 1);
	if (!m->slot[i].val)
		m->count++;
	m->slot[i] = (MapSlot){key, val};
}

/* ---- strings ---- */

/* p, the arena's newest allocation of old bytes, grown in place to size when its chunk has the
 * room; else NULL. */
static void *arena_grow_in_place(void *p, size_t old, size_t size)
{
	Chunk *c = main_arena.chunks;
	size_t a = (old + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
	size_t b = (size + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
	if (!p || !c || (char *)p + a != (char *)c->data + c->used || c->cap - (c->used - a) < b)
		return NULL;
	c->used += b - a;
	main_arena.used += b - a;
	return p;
}

/* A string grows in place while it is the arena's newest allocation (most do: a function's
 * code is written line by line), else into a buffer twice its size, the old one left in the
 * arena. */
void str_reserve(Str *s, size_t extra)
{
	if (s->len + extra + 1 <= s->cap)
		return;
	size_t cap = s->cap ? s->cap : 256;
	while (cap < s->len + extra + 1)
		cap *= 2;
	if (s->cap && arena_grow_in_place(s->buf, s->cap, cap)) {
		s->cap = cap;
		return;
	}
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

void str_putn(Str *s, const char *t, size_t n)
{
	str_reserve(s, n);
	if (n)
		memcpy(s->buf + s->len, t, n);
	s->len += n;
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
 * that it neither fails to compile nor silently turns to zero; an error blames the current
 * context. */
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
