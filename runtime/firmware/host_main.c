/*
 * host_main.c: fw_step on the host: integrate the biped with the firmware loop and print the
 * final state, for comparison with CVODE.
 *
 * usage: fw_host T_END STEP alpha beta alpha_dot beta_dot
 *
 * Requires: fw_step.c and the generated biped.  Produces: the final state on stdout.
 */
#include "fw_step.h"

#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
	if (argc != 7) {
		fprintf(stderr, "usage: fw_host T_END STEP alpha beta alpha_dot beta_dot\n");
		return 2;
	}
	double t_end = atof(argv[1]), h = atof(argv[2]);
	fw_real x[2 * BIPED_NQ], p[] = BIPED_P_DEFAULTS, u[] = BIPED_U_DEFAULTS;
	for (int i = 0; i < 2 * BIPED_NQ; i++)
		x[i] = (fw_real)atof(argv[3 + i]);
	long steps = (long)(t_end / h + 0.5);
	for (long s = 0; s < steps; s++)
		if (fw_step(x, (fw_real)h, p, u)) {
			fprintf(stderr, "fw_host: the mass matrix is not positive definite at step %ld\n", s);
			return 1;
		}
	for (int i = 0; i < 2 * BIPED_NQ; i++)
		printf("%s%.17g", i ? " " : "", (double)x[i]);
	putchar('\n');
	return 0;
}
