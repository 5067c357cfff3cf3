/*
 * stage.c: the generator's files: the templates read whole, the outputs staged and committed.
 *
 * Requires: util.c (arena, strings, diagnostics) and outset.c (the write-aside-and-rename of a
 *   set of files, git's lockfile).  Produces: read_file (a regular file whole; anything else,
 *   a FIFO or a device, is refused with the reason, never waited on); out_stage, out_commit and
 *   out_discard: the files of one output set (a model's six, or the registry) are written to
 *   temporaries beside their targets and appear only when the whole set succeeded, together.
 *   Concurrent runs into one folder commit one after the other (a lock on the folder).
 * Breaks: an error while a set is pending leaves its temporaries until the error's frame calls
 *   out_discard (the pipeline's does, before it frees the engine); a signal removes them
 *   (outset.c's handler).
 */
#include "eomgen.h"
#include "outset.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

char *read_file(const char *path, size_t *len, const char **why)
{
	/* O_NONBLOCK: a FIFO with no writer opens at once (and is then refused below). */
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	struct stat st;
	if (fd < 0 || fstat(fd, &st) != 0) {
		*why = strerror(errno);
		if (fd >= 0)
			close(fd);
		return NULL;
	}
	if (!S_ISREG(st.st_mode)) {
		*why = S_ISDIR(st.st_mode) ? "it is a folder, not a regular file"
		                           : "it is not a regular file (a FIFO, device or socket)";
		close(fd);
		return NULL;
	}
	FILE *f = fdopen(fd, "rb");
	if (!f) {
		*why = strerror(errno);
		close(fd);
		return NULL;
	}
	Str s = {0};
	char buf[65536];
	size_t n;
	str_putn(&s, "", 0);    /* an empty file is "" */
	while ((n = fread(buf, 1, sizeof buf, f)) > 0)
		str_putn(&s, buf, n);
	int bad = ferror(f);
	int saved = errno;
	fclose(f);
	if (bad) {
		*why = strerror(saved);
		return NULL;
	}
	*len = s.len;
	return s.buf;
}

/* The output set being staged: one per model (or registry), committed all together. */
static Outset *pending;
static char pending_err[1024];
static char *pending_dir;

void out_stage(const char *dir, const char *name, const Str *content)
{
	if (!pending) {
		pending = outset_new(pending_err, sizeof pending_err);
		if (!pending)
			fatal_at((Loc){0}, "%s", pending_err);
		pending_dir = arena_strndup(dir, strlen(dir));
	}
	Str path = {0};
	str_printf(&path, "%s/%s", dir, name);
	int i = outset_add(pending, path.buf);
	FILE *f = i < 0 ? NULL : outset_file(pending, i);
	if (!f)
		fatal_at((Loc){0}, "%s", pending_err);
	if (content->len && fwrite(content->buf, 1, content->len, f) != content->len) {
		char shown[512];
		int why = errno;
		fatal_at((Loc){0}, "cannot write '%s': %s", outset_escape(shown, sizeof shown, path.buf),
		         strerror(why ? why : EIO));
	}
}

/* Concurrent runs into one folder commit one after the other (a lock on the folder itself,
 * so no file is added to it): a set never mixes with another run's. */
void out_commit(void)
{
	int dfd = open(pending_dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (dfd >= 0)
		while (flock(dfd, LOCK_EX) != 0 && errno == EINTR)
			;
	int bad = outset_commit(pending);
	if (dfd >= 0)
		close(dfd);
	outset_free(pending);
	pending = NULL;
	if (bad)
		fatal_at((Loc){0}, "%s", pending_err);
}

void out_discard(void)
{
	outset_free(pending);
	pending = NULL;
}
