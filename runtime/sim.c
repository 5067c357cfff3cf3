/*
 * sim.c: the simulation driver, models by name, and a model's dimension.
 *
 * Requires: eom.h; rhs.c and constrained.c, the right-hand sides (one chosen for the model at
 *   init, as sim->rhs, which the integrators evaluate), constrained.c's initial projection,
 *   multipliers and projection; an integrator only through its RtIntegratorOps in
 *   rt_integrators[] (a model with constraints: rt_constrained_integrators[]), asked whether
 *   it projects (RtIntegratorOps.projects).
 * Produces: rt_find_model, rt_model_dim, rt_options_default, rt_sim_init, rt_sim_advance,
 *   rt_sim_free, rt_rhs (sim->rhs).
 *   rt_sim_init takes NULL for the parameters, inputs and positions (the model's defaults), the
 *   velocities (zero) and the options (rt_options_default).  A simulation checks its
 *   dimension (2 or 3), its initial state (finite, with finite accelerations and energy and a
 *   positive definite M) and its events' restitutions of parameters (in [0, 1]: each impact's reset is called once
 *   for its code RT_RESET_RESTITUTION) before the integrator starts, and its state after every
 *   advance.  rt_sim_advance
 *   integrates past a model's events; walk.c, above, stops at them (its state freed here
 *   through sim->walk_free).
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ORDER: RtIntegrator */
static const RtIntegratorOps *const rt_integrators[RT_NINTEGRATORS] = {
	[RT_CVODE] = &rt_cvode_ops,
	[RT_RK4] = &rt_rk4_ops,
};

/* The same for a model with constraints: CVODE projected after every step; RK4 as it is
 * (rt_sim_advance projects its outputs).  ORDER: RtIntegrator */
static const RtIntegratorOps *const rt_constrained_integrators[RT_NINTEGRATORS] = {
	[RT_CVODE] = &rt_cvode_proj_ops,
	[RT_RK4] = &rt_rk4_ops,
};

const RtModel *rt_find_model(const char *name)
{
	for (int i = 0; rt_models[i]; i++)
		if (!strcmp(rt_models[i]->name, name))
			return rt_models[i];
	return NULL;
}

int rt_model_dim(const RtModel *m)
{
	return m->dim == 3 ? 3 : 2;
}

RtOptions rt_options_default(void)
{
	RtOptions o;
	memset(&o, 0, sizeof o);
	o.integrator = rt_have_cvode() ? RT_CVODE : RT_RK4;
	o.rtol = 1e-10;
	o.atol = 1e-12;
	o.step = 1e-3;
	return o;
}

int rt_sim_init(RtSim *sim, const RtModel *m, int method, const double *p, const double *u,
                const double *q0, const double *qd0, const RtOptions *opt)
{
	memset(sim, 0, sizeof *sim);
	if (!m) {
		snprintf(sim->error, sizeof sim->error, "no model (NULL: a name rt_find_model does "
		         "not know?)");
		return -1;
	}
	if ((unsigned)method >= RT_NMETHODS) {
		snprintf(sim->error, sizeof sim->error, "no method %d (RT_LAGRANGE or RT_TMT)", method);
		return -1;
	}
	if (m->dim != 0 && m->dim != 2 && m->dim != 3) {
		snprintf(sim->error, sizeof sim->error, "model '%s' has dimension %d: 2 (planar) or 3 "
		         "(spatial) only", m->name, m->dim);
		return -1;
	}
	/* NULL: the model's own arrays, which outlive the simulation (sim->p, sim->u are kept) */
	p = p ? p : m->p_defaults;
	u = u ? u : m->u_defaults;
	q0 = q0 ? q0 : m->q_init;
	/* a descriptor written by hand may have no defaults */
	if ((!p && m->np) || (!q0 && m->nq)) {
		snprintf(sim->error, sizeof sim->error, "model '%s' has no default %s: give them",
		         m->name, p || !m->np ? "positions" : "parameters");
		return -1;
	}
	sim->model = m;
	sim->method = &m->methods[method];
	sim->rhs = rt_nmultipliers(m) ? rt_constrained_rhs : rt_unconstrained_rhs;
	sim->p = p;
	sim->u = u;
	sim->n = 2 * m->nq;
	sim->opt = opt ? *opt : rt_options_default();
	opt = &sim->opt;
	if ((unsigned)opt->integrator >= RT_NINTEGRATORS) {
		snprintf(sim->error, sizeof sim->error, "no integrator %d", (int)opt->integrator);
		return -1;
	}
	sim->x = calloc((size_t)sim->n, sizeof *sim->x);
	sim->work = calloc((size_t)m->nq * (size_t)m->nq + (size_t)m->nq, sizeof *sim->work);
	sim->ut = calloc((size_t)m->nu + 1, sizeof *sim->ut);
	double *xdot = calloc((size_t)sim->n, sizeof *xdot);
	if (!sim->x || !sim->work || !sim->ut || !xdot) {
		free(xdot);
		snprintf(sim->error, sizeof sim->error, "out of memory");
		return -1;
	}
	memcpy(sim->x, q0, sizeof(double) * (size_t)m->nq);
	if (qd0)    /* NULL: the model's velocities lines, or at rest (calloc's zeros) */
		memcpy(sim->x + m->nq, qd0, sizeof(double) * (size_t)m->nq);
	else if (m->velocities)
		m->velocities(p, sim->x + m->nq);
	int r = 0;
	for (int i = 0; i < sim->n && !r; i++)
		if (!isfinite(sim->x[i])) {
			rt_describe_state(sim, 0, sim->x, "the initial state is not finite");
			r = -1;
		}
	if (!r && rt_nmultipliers(m))
		r = rt_constrained_init_given(sim, qd0 || !m->velocities ? NULL
		                                                   : m->velocity_given);
	if (!r && (r = rt_rhs(sim, 0, sim->x, xdot)) > 0)
		rt_describe_state(sim, 0, sim->x, "the accelerations are not finite");
	if (!r) {
		double tv[2];
		m->energy(sim->x, sim->x + m->nq, p, tv);
		if (!isfinite(tv[0] + tv[1])) {
			char msg[160];
			snprintf(msg, sizeof msg, "the energy is not finite (T = %g, V = %g): the state is "
			         "beyond what double precision can integrate", tv[0], tv[1]);
			rt_describe_state(sim, 0, sim->x, msg);
			r = -1;
		}
	}
	/* a restitution of parameters, outside [0, 1] at these: every impact's reset says so at
	 * any state (its outputs into xdot, unused) */
	for (int i = 0; i < m->nevents && !r && sim->method->events; i++) {
		const RtEvent *ev = &sim->method->events[i];
		double imp[3] = {0, 0, 0};
		if (ev->reset && ev->point >= 0 &&
		    ev->reset(sim->x, sim->x + m->nq, p, xdot, xdot + m->nq, imp) == RT_RESET_RESTITUTION) {
			snprintf(sim->error, sizeof sim->error, "the restitution of event %s is %.15g at "
			         "these parameters, outside [0, 1]: %s", ev->name, imp[0], imp[0] > 1
			         ? "above 1 the impact would create energy"
			         : "below 0 the point's constrained velocity would keep its sign");
			r = -1;
		}
	}
	free(xdot);
	if (r)
		return -1;
	sim->ops = (rt_nmultipliers(m) ? rt_constrained_integrators : rt_integrators)[opt->integrator];
	if (rt_nmultipliers(m) && rt_constrained_lambda(sim))
		return -1;
	if (sim->ops->init(sim))
		return -1;
	return 0;
}

int rt_sim_advance(RtSim *sim, double tout)
{
	int r = sim->ops->advance(sim, tout);
	sim->ops->stats(sim);
	/* an integrator that does not project (RK4): back onto the constraints at every output */
	if (!r && rt_nmultipliers(sim->model) && !sim->ops->projects)
		r = rt_constrained_project(sim, sim->x, NULL, NULL);
	if (!r && rt_nmultipliers(sim->model))
		r = rt_constrained_lambda(sim);
	for (int i = 0; i < sim->n && !r; i++)
		if (!isfinite(sim->x[i])) {
			rt_describe_state(sim, sim->t, sim->x, "the state is not finite");
			r = -1;
		}
	return r;
}

int rt_rhs(RtSim *sim, double t, const double *x, double *xdot)
{
	return sim->rhs(sim, t, x, xdot);
}

void rt_sim_free(RtSim *sim)
{
	if (sim->walk_free)
		sim->walk_free(sim);
	if (sim->ops)
		sim->ops->free(sim);
	rt_constrained_free(sim);
	free(sim->x);
	free(sim->work);
	free(sim->ut);
	sim->x = sim->work = sim->ut = NULL;
	sim->ops = NULL;
}
