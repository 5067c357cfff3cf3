/*
 * home.h: where the tools come from: their version and the folders they read at run time.
 *
 * Requires: POSIX.1-2008 and Linux's /proc/self/exe.  Produces: the one version string of
 *   eomgen, eomsim and eomrt (EOMGEN_VERSION, set by the Makefile's VERSION), and the folders
 *   of the templates and of the runtime's header, found relative to the running program so
 *   that a moved install works.
 */
#ifndef HOME_H
#define HOME_H

#include <stddef.h>

extern const char home_version[];

/* The folder rel under the install the running program belongs to: EXE/../rel when it holds
 * the file probe ("share/eomgen/templates" and "registry.c.in"), else fallback (the source
 * tree's folder, compiled in).  Returns buf (size n) or fallback. */
const char *home_dir(char *buf, size_t n, const char *rel, const char *probe,
                     const char *fallback);

/* The templates' folder: beside the program's install, else the source tree's. */
const char *home_templates(char *buf, size_t n);

#endif
