# rt_sim_init takes NULL where eom.h allows it: on a pendulum, a cart-pole (inputs) and a
# four-bar (constraints), (p, u, q0, NULL velocities, opt) and all five NULL run to exactly the
# state of the same run given the model's defaults, zero velocities and the options eom.h
# documents, written out by hand (before, NULL velocities crashed with SIGSEGV);
# rt_options_default is those options; a NULL model and an unknown method are refused in
# sim.error, and so is a zeroed RtOptions asking for RK4 (a step of 0).
# needs: pkg-config apt-get install pkgconf
# setup: make -s install B=$B PREFIX=$(realpath $W)/p >$W/make.log
# setup: sed -n '/^#include/,$p' $CASE >$W/nulls.c
# run: export PKG_CONFIG_PATH=$(realpath $W)/p/lib/pkgconfig && $CC $STRICT $([ "${SANITIZE:-0}" = 1 ] && echo -fsanitize=address,undefined) $W/nulls.c $(pkg-config --cflags --libs eomrt) -o $W/nulls && $W/nulls
# stdout: pendulum: NULL velocities: same state at t = 0.5
# stdout: pendulum: all NULL: same state at t = 0.5
# stdout: cartpole: NULL velocities: same state at t = 0.5
# stdout: cartpole: all NULL: same state at t = 0.5
# stdout: fourbar: NULL velocities: same state at t = 0.5
# stdout: fourbar: all NULL: same state at t = 0.5
# stdout: defaults as documented
# stdout: NULL model refused: no model
# stdout: method 2 refused: no method 2
# stdout: zeroed RK4 options refused: the RK4 step must be positive
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <eom.h>

/* sim at t = 0.5, or NULL with the reason on stdout */
static double *run(RtSim *sim, const char *what)
{
	if (rt_sim_advance(sim, 0.5)) {
		printf("%s: %s\n", what, sim->error);
		return NULL;
	}
	return sim->x;
}

int main(void)
{
	static const char *const names[] = {"pendulum", "cartpole", "fourbar"};
	RtOptions doc;    /* eom.h's defaults, by hand */
	memset(&doc, 0, sizeof doc);
	doc.integrator = rt_have_cvode() ? RT_CVODE : RT_RK4;
	doc.rtol = 1e-10;
	doc.atol = 1e-12;
	doc.step = 1e-3;
	int fails = 0;
	for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
		const RtModel *m = rt_find_model(names[i]);
		if (!m) {
			printf("%s: not built in\n", names[i]);
			return 1;
		}
		double *zero = calloc((size_t)m->nq, sizeof *zero);
		RtSim ref, a, b;
		int r = rt_sim_init(&ref, m, RT_LAGRANGE, m->p_defaults, m->u_defaults, m->q_init, zero,
		                    &doc);
		r |= rt_sim_init(&a, m, RT_LAGRANGE, m->p_defaults, m->u_defaults, m->q_init, NULL,
		                 &doc);
		r |= rt_sim_init(&b, m, RT_LAGRANGE, NULL, NULL, NULL, NULL, NULL);
		double *x = r ? NULL : run(&ref, "reference");
		double *xa = r ? NULL : run(&a, "NULL velocities");
		double *xb = r ? NULL : run(&b, "all NULL");
		if (r)
			printf("%s: init: %s%s%s\n", names[i], ref.error, a.error, b.error);
		if (x && xa)
			printf("%s: NULL velocities: %s state at t = %g\n", names[i],
			       memcmp(x, xa, sizeof *x * (size_t)ref.n) ? "another" : "same", a.t);
		if (x && xb)
			printf("%s: all NULL: %s state at t = %g\n", names[i],
			       memcmp(x, xb, sizeof *x * (size_t)ref.n) ? "another" : "same", b.t);
		fails |= !x || !xa || !xb;
		rt_sim_free(&ref);
		rt_sim_free(&a);
		rt_sim_free(&b);
		free(zero);
	}
	RtOptions d = rt_options_default();
	if (d.integrator == doc.integrator && d.rtol == doc.rtol && d.atol == doc.atol &&
	    d.step == doc.step && !d.lmm_bdf && !d.input && !d.input_ctx && !d.jac_fd &&
	    d.step_time == 0)
		printf("defaults as documented\n");
	RtSim s;
	if (rt_sim_init(&s, NULL, RT_LAGRANGE, NULL, NULL, NULL, NULL, NULL))
		printf("NULL model refused: %s\n", s.error);
	rt_sim_free(&s);
	if (rt_sim_init(&s, rt_find_model("pendulum"), RT_NMETHODS, NULL, NULL, NULL, NULL, NULL))
		printf("method %d refused: %s\n", RT_NMETHODS, s.error);
	rt_sim_free(&s);
	RtOptions zeroed;
	memset(&zeroed, 0, sizeof zeroed);
	zeroed.integrator = RT_RK4;
	if (rt_sim_init(&s, rt_find_model("pendulum"), RT_LAGRANGE, NULL, NULL, NULL, NULL, &zeroed))
		printf("zeroed RK4 options refused: %s\n", s.error);
	rt_sim_free(&s);
	return fails;
}
