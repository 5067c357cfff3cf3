/*
 * fuzz.c: the whole generator on arbitrary bytes.
 *
 * As a libFuzzer target (make fuzz): the bytes as a model, through the whole pipeline (read,
 * both derivations, canonical form, cross-check, energy, and the C of every function scheduled
 * in double and float).  A user error returns through the pipeline's error path; anything else
 * (a crash, a sanitizer report, a leak, a failed assert) is a finding.  Built with
 * -DFUZZ_REPLAY it is a program that runs the same on every file named on its command line, in
 * one process: make test replays the corpus and every bad model that way, and under the
 * sanitizers LeakSanitizer then checks that no error path leaks.
 */
#include "../../gen/eomgen.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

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
	if (pipeline_run(&o, &p) == 0)
		engine_free();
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
