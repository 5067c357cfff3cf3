/*
 * fuzz.c: the whole generator on arbitrary bytes.
 *
 * As a libFuzzer target (make fuzz): the bytes as a model, through the whole pipeline (read,
 * both derivations, canonical form, cross-check, energy, and the C of every function scheduled
 * in double and float).  A user error returns through the pipeline's error path; anything else
 * (a crash, a sanitizer report, a leak, a failed assert) is a finding.  Built with
 * -DFUZZ_REPLAY it is a program that runs the same on every file named on its command line, in
 * one process: make test replays the corpus and every bad model that way, and under the
 * sanitizers LeakSanitizer then checks that no error path leaks.  A sample of the models that
 * succeed is also written out and compiled strictly (compile_sample).
 */
#include "../../gen/eomgen.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* With FUZZ_COMPILE_DIR and FUZZ_TEMPLATES set, every FUZZ_COMPILE_EVERY-th model that
 * succeeds (default 16) is also written there, double and float in turn, and each generated .c
 * compiled with $FUZZ_CC (default cc) and the strict flags: a file that does not compile is a
 * finding. */
#define STRICT "-std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wdouble-promotion -Wshadow " \
               "-Wcast-qual -Werror"

static void compile_sample(const char *text, size_t size, const RealType *rt)
{
	static unsigned good;
	const char *dir = getenv("FUZZ_COMPILE_DIR"), *tmpl = getenv("FUZZ_TEMPLATES");
	const char *every = getenv("FUZZ_COMPILE_EVERY"), *cc = getenv("FUZZ_CC");
	unsigned n = every ? (unsigned)strtoul(every, NULL, 10) : 16;
	if (!dir || !tmpl || !n || good++ % n)
		return;
	const RealType *r = &rt[(good / n) % 2];
	EmitOpts eo = {dir, tmpl, r, 0, ""};
	PipeOpts o = {.path = "fuzz.model", .text = text, .len = size, .emit = &eo};
	Pipe p;
	if (pipeline_run(&o, &p) != 0)
		return;
	Str cmd = {0};
	static const char *const kinds[3] = {"lagrange", "tmt", "model"};
	for (int k = 0; k < 3; k++) {
		cmd.len = 0;
		str_printf(&cmd, "%s %s -c '%s/%s_%s.c' -o /dev/null", cc ? cc : "cc", STRICT, dir,
		           p.m->name, kinds[k]);
		if (system(cmd.buf) != 0) {
			fprintf(stderr, "fuzz: generated C does not compile (%s): %s\n", r->real, cmd.buf);
			abort();
		}
	}
	engine_free();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const RealType rt[2] = {{"double", ""}, {"float", "f"}};
	char *text = malloc(size + 1);
	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = 0;
	util_quiet = 1;
	util_max_memory = (size_t)256 << 20;
	PipeOpts o = {.path = "fuzz.model", .text = text, .len = size, .schedule = rt,
	              .nschedule = 2};
	Pipe p;
	if (pipeline_run(&o, &p) == 0) {
		engine_free();
		compile_sample(text, size, rt);
	}
	free(text);
	return 0;
}

#ifdef FUZZ_REPLAY
int main(int argc, char **argv)
{
	for (int i = 1; i < argc; i++) {
		FILE *f = fopen(argv[i], "rb");
		if (!f) {
			fprintf(stderr, "fuzz: cannot read %s\n", argv[i]);
			return 1;
		}
		static uint8_t buf[1 << 20];
		size_t n = fread(buf, 1, sizeof buf, f);
		fclose(f);
		LLVMFuzzerTestOneInput(buf, n);
	}
	printf("replayed %d inputs\n", argc - 1);
	return 0;
}
#endif
