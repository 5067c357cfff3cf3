/* check.h: the tests' assertion and case reporting: "ok NAME" / "not ok NAME" per case. */
#ifndef CHECK_H
#define CHECK_H

#include <stdio.h>

static int failures;

#define EXPECT(cond, ...)                                                                        \
	do {                                                                                     \
		if (!(cond)) {                                                                   \
			fprintf(stderr, "  %s:%d: ", __FILE__, __LINE__);                        \
			fprintf(stderr, __VA_ARGS__);                                            \
			fputc('\n', stderr);                                                     \
			failures++;                                                              \
		}                                                                                \
	} while (0)

static void run(const char *name, void (*fn)(void))
{
	int before = failures;
	fn();
	printf("%s %s\n", failures == before ? "ok" : "not ok", name);
}

#endif
