/*
 * fuzz.c: the whole generator on arbitrary bytes.
 *
 * As a libFuzzer target (make fuzz): read the bytes as a model; when they are one, derive both
 * ways, bring every cell to canonical form, cross-check, and schedule the C of every function.
 * A user error returns through util_on_error; anything else (a crash, a sanitizer report, a
 * leak, a failed assert) is a finding.  Built with -DFUZZ_REPLAY it is a program that runs the
 * same on every file named on its command line: make test replays the corpus that way.
 */
#include "../../gen/eomgen.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void generate(const char *text, size_t size)
{
	ex_init();
	Model *m = read_model_text("fuzz.model", text, size, NULL, 0);
	Eom lag, tmt;
	lagrange_derive(m, &lag);
	tmt_derive(m, &tmt);
	Eom c[2] = {lag, tmt};
	for (int k = 0; k < 2; k++) {
		size_t n = (size_t)c[k].n;
		c[k].M = arena_alloc(sizeof(Node *) * n * n);
		c[k].F = arena_alloc(sizeof(Node *) * n);
		memcpy(c[k].M, k ? tmt.M : lag.M, sizeof(Node *) * n * n);
		memcpy(c[k].F, k ? tmt.F : lag.F, sizeof(Node *) * n);
		eom_canon(&c[k]);
	}
	FILE *null = fopen("/dev/null", "w");
	if (null) {
		check_eoms(null, m, &lag, &tmt, &c[0], &c[1]);
		fclose(null);
	}
	static const RealType rt[2] = {{"double", ""}, {"float", "f"}};
	for (int k = 0; k < 2; k++) {
		Str code = {0};
		OpCount ops = {0};
		cse_emit(&code, c[k].M, c[k].n * c[k].n, "M", &rt[k], &ops);
		cse_emit(&code, c[k].F, c[k].n, "F", &rt[k], &ops);
	}
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	jmp_buf on_error;
	char *text = malloc(size + 1);
	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = 0;
	util_quiet = 1;
	util_max_memory = (size_t)256 << 20;
	util_on_error = &on_error;
	if (!setjmp(on_error))
		generate(text, size);
	util_on_error = NULL;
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
