/*
 * home.c: the tools' version and the folders they find relative to themselves.
 *
 * Requires: home.h; /proc/self/exe (Linux).  Produces: home_version; home_dir and
 *   home_templates, which try the install around the running program (bin/.. holding
 *   share/eomgen/templates, include) before the source tree's folders compiled in
 *   (EOMGEN_TEMPLATES).
 */
#include "home.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef EOMGEN_VERSION
#define EOMGEN_VERSION "unknown"
#endif
#ifndef EOMGEN_TEMPLATES
#define EOMGEN_TEMPLATES "templates"
#endif

const char home_version[] = EOMGEN_VERSION;

const char *home_dir(char *buf, size_t n, const char *rel, const char *probe,
                     const char *fallback)
{
	char exe[4096];
	ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
	if (len <= 0 || (size_t)len >= sizeof exe - 1)
		return fallback;
	exe[len] = 0;
	char *slash = strrchr(exe, '/');
	if (!slash)
		return fallback;
	*slash = 0;
	struct stat st;
	int w = snprintf(buf, n, "%s/../%s/%s", exe, rel, probe);
	if (w < 0 || (size_t)w >= n || stat(buf, &st) != 0 || !S_ISREG(st.st_mode))
		return fallback;
	snprintf(buf, n, "%s/../%s", exe, rel);
	return buf;
}

const char *home_templates(char *buf, size_t n)
{
	return home_dir(buf, n, "share/eomgen/templates", "registry.c.in", EOMGEN_TEMPLATES);
}
