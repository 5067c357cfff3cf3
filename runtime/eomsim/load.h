/*
 * load.h: a model file turned into a loaded RtModel (load.c).
 *
 * Requires: eom.h.  Produces: rt_load, which generates a model file with the generator linked
 *   in (libeomgen), compiles it with the system C compiler into a shared object, keeps that in
 *   a cache keyed by the model text, the generator, its templates and the flags, and dlopens
 *   it, never an object or cache folder that is not the user's own, is writable by others or
 *   does not match the hash its entry records (load.c says how).
 */
#ifndef LOAD_H
#define LOAD_H

#include "eom.h"

#include <stddef.h>

typedef struct {
	const char *cc;         /* the C compiler and any words before the flags, split at white
	                         * space, no shell (NULL: "cc") */
	const char *cflags;     /* its flags, split at white space, no shell (NULL: "-O2") */
	int no_cache;           /* build in a temporary folder, removed once loaded */
	int quiet;              /* nothing on stdout, the generator's warnings held back (not its
	                         * errors) */
} RtLoadOpts;

typedef struct {
	const RtModel *model;
	void *handle;           /* dlopen's */
	int generated;          /* 1: generated and compiled by this run; 0: from the cache */
} RtLoaded;

/* Whether a model argument names a file rather than a built-in model: "-" (standard input),
 * a path with a '/', or a name ending in ".model". */
int rt_model_is_file(const char *arg);

/* Load the model file path ("-": standard input).  0, or -1: the generator's own messages are
 * on stderr already and err is empty, or err holds the reason (without "eomsim: error: "). */
int rt_load(const char *path, const RtLoadOpts *o, RtLoaded *out, char *err, size_t errsize);

/* dlclose what rt_load opened (a zeroed RtLoaded is fine). */
void rt_unload(RtLoaded *l);

#endif
