/*
 * check.h: the one reporting convention of the C test programs (unit, runtime, numeric,
 * float_check, baked_check, closed_form).
 *
 * Requires: nothing but stdio.  Produces, for tests/run.sh's `cases`:
 * - one case per function, run by run(NAME, fn): stdout gets exactly one line, "ok NAME" or
 *   "not ok NAME", and nothing else ever goes to stdout;
 * - inside a case, EXPECT(cond, printf-format, ...) for every assertion: a false cond counts a
 *   failure and prints its reason on stderr as "  FILE:LINE: reason";  only the first
 *   CHECK_SHOWN reasons of a case are printed, the rest are counted in one closing line;
 * - measurements worth seeing (worst errors, counts) go to stderr, indented by two spaces;
 * - main returns failures != 0, so that run.sh also catches a program that stops early.
 * A case named by a model is built at run time (snprintf into a buffer): run copies nothing,
 * the name only has to live until run returns.
 */
#ifndef CHECK_H
#define CHECK_H

#include <stdio.h>

#define CHECK_SHOWN 10

static int failures;
static int check_case_start;  /* failures when the current case began */

#define EXPECT(cond, ...)                                                                        \
	do {                                                                                     \
		if (!(cond)) {                                                                   \
			if (failures - check_case_start < CHECK_SHOWN) {                         \
				fprintf(stderr, "  %s:%d: ", __FILE__, __LINE__);                \
				fprintf(stderr, __VA_ARGS__);                                    \
				fputc('\n', stderr);                                             \
			}                                                                        \
			failures++;                                                              \
		}                                                                                \
	} while (0)

static void run(const char *name, void (*fn)(void))
{
	check_case_start = failures;
	fn();
	int n = failures - check_case_start;
	if (n > CHECK_SHOWN)
		fprintf(stderr, "  %s: %d more failures not shown\n", name, n - CHECK_SHOWN);
	printf("%s %s\n", n == 0 ? "ok" : "not ok", name);
	fflush(stdout);
}

#endif
