/*
 * pipeline.c: the one owner of the engine's lifetime and of the sequence of phases.
 *
 * Requires: options (PipeOpts).  Produces: read -> (a 3-D model: the canonical form's product mode,
 * canon.c, from here on; or the structured form, by --form or for a model whose orientations
 * compose more than FORM_MAX_ROTATIONS moving rotations) -> derive (Lagrange, TMT) -> canonical
 * form -> events (event.c: their impacts' extended mass matrices by both methods) -> cross-check;
 * then with check_only the Jacobians and their cross-check; with emit the energy -> emission of M
 * and F (emit_methods) -> the Jacobians and their cross-check -> kinematics (kinematics.c) ->
 * emission of the rest and the files (emit_model) -> with registry, that model's eom_models.c; or
 * scheduling; in that order, as one call.  The memos of a phase that the next ones hardly use are
 * dropped after it (the derivatives' after the derivations, the polynomials of each derivation's
 * cells after their canonical form and after the Jacobians, and after Lagrange's equations taken
 * on the forms those they went through, the cells' own kept): they were most of a big model's
 * memory, and what is made again comes back as the same nodes.  The eomgen command, eomsim's cache
 * (load.c), the fuzz harness and the tests all run a model through it.  Every phase below it is
 * reset from here (no phase resets another), and the one error frame is made here (guarded): after
 * an error, pipeline_run and pipeline_registry discard the output staged so far, free the engine
 * and the scratch arena and return the error's status; after pipeline_run's success the engine
 * stays alive for the caller to inspect until engine_free.  Breaks: the previous model's nodes
 * (engine_init).
 */
#include "eomgen.h"

#include <string.h>
#include <time.h>

void engine_init(void)
{
	read_reset();
	diff_reset();
	share_reset();
	common_reset();
	canon_reset();
	scratch_free_all();
	ex_init();
}

/* Everything the engine holds, for a clean exit and for callers that run many models. */
void engine_free(void)
{
	read_reset();
	diff_reset();
	share_reset();
	common_reset();
	canon_reset();
	scratch_free_all();
	ex_reset();
	arena_free_all();
}

static void phase(int dump, const char *name)
{
	if (dump)
		fprintf(util_deferred(), "eomgen: after %-9s %10u nodes, %7.2f s, %8.1f MiB\n", name,
		        ex_count(), (double)clock() / CLOCKS_PER_SEC, (double)arena_used() / (1 << 20));
}

/* The model's own expressions that the cells combine, each in canonical form under its own
 * location, so that a limit reached by one of them (a coefficient that overflows) points at
 * its line rather than at a cell.  The forms are memoised: the cells reuse them. */
static void canon_sources(const Model *m)
{
	Loc prev = ctx_enter(m->potential_loc.src ? m->potential_loc : m->name_loc);
	if (!ex_is_zero(m->potential))
		canon(m->potential);
	for (int j = 0; j < m->nq; j++) {
		ctx_enter(m->force_loc[j].src ? m->force_loc[j] : m->name_loc);
		canon(m->force[j]);
	}
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		ctx_enter(bd->loc);
		Node *own[6] = {bd->x, bd->y, bd->phi, bd->fx, bd->fy, bd->tau};
		for (int k = 0; k < 6; k++) {
			if (k == 3 && bd->load_loc.src)
				ctx_enter(bd->load_loc);
			if (own[k])
				canon(own[k]);
		}
		if (m->dim != 3)
			continue;
		/* a 3-D body's z and R, then its load's fz and torque */
		ctx_enter(bd->loc);
		canon(bd->z);
		for (int k = 0; k < 9 && bd->R[0]; k++)
			canon(bd->R[k]);
		if (bd->load_loc.src)
			ctx_enter(bd->load_loc);
		Node *load[4] = {bd->fz, bd->tq[0], bd->tq[1], bd->tq[2]};
		for (int k = 0; k < 4; k++)
			if (load[k])
				canon(load[k]);
	}
	ctx_leave(prev);
}

/* The Jacobians of both canonical Eoms, in place, and their cross-check.  Where the check found
 * every cell of M and F one node in both, the TMT Eom's Jacobians are the Lagrange Eom's (they
 * are functions of those cells alone): derived again, they would come out the same nodes, at
 * the cost of deriving them. */
static void jacobians(const PipeOpts *o, Pipe *p)
{
	jac_derive(p->m, &p->clag);
	if (!jac_share(&p->clag, &p->ctmt))
		jac_derive(p->m, &p->ctmt);
	p->jcheck = jac_check(&p->clag, &p->ctmt);
	canon_forget();
	phase(o->dump, "jacobians");
}

/* The rotations of R that depend on the coordinates, counted through the products the model
 * wrote (read_rotation_factors). */
static int moving_rotations(Node *const *R)
{
	Node *A[9], *B[9];
	if (read_rotation_factors(R, A, B))
		return moving_rotations(A) + moving_rotations(B);
	for (int k = 0; k < 9; k++)
		if (R[k]->syms & EX_SYMS_Q)
			return 1;
	return 0;
}

static int structured_form(const PipeOpts *o, const Model *m)
{
	if (o->form != FORM_AUTO)
		return o->form == FORM_STRUCTURED;
	if (m->dim != 3)
		return 0;
	for (int b = 0; b < m->nbodies; b++)
		if (m->bodies[b].R[0] && moving_rotations(m->bodies[b].R) > FORM_MAX_ROTATIONS)
			return 1;
	return 0;
}

/* The forces the TMT file prints: the canonical cells, or the derivation's own DAG where that
 * costs at most half their operations: its sweep over a chain's shared prefix sums (tmt.c)
 * grows as the number of links, where the expanded cells grow as its square.  The two are one
 * value: the cross-check compared the canonical forms of exactly these cells.  Where the
 * saving is smaller the canonical cells are kept, so that the two files stay equal but for the
 * method's name, and diff remains the user's check.  Models of fewer than TMT_DAG_MIN_Q
 * coordinates are not asked (their expanded forms are the shorter, and asking makes nodes that
 * would reorder their files' temporaries). */
#define TMT_DAG_MIN_Q 4

static void tmt_forces(Pipe *p)
{
	int n = p->m->nq;
	if (canon_structured() || n < TMT_DAG_MIN_Q)
		return;
	p->forces_cost[0] = emit_cost(p->tmt.F, n);
	p->forces_cost[1] = emit_cost(p->ctmt.F, n);
	p->forces_as_derived = 2 * p->forces_cost[0] <= p->forces_cost[1];
}

/* The TMT file's accel: by the articulated-body recursion (aba.c) where the model is a tree it
 * serves, its result agrees with M and F (r'(M qdd - F) = 0 at random points, r random) and,
 * under --accel auto, it costs fewer operations than dynamics and the solve (models of fewer
 * than TMT_DAG_MIN_Q coordinates keep the solve without asking); --accel recursion insists,
 * --accel solve never asks. */
#define TMT_ACCEL_POINTS 8

static void tmt_accel(const PipeOpts *o, Pipe *p)
{
	int n = p->m->nq, insist = o->accel == ACCEL_RECURSION;
	if (o->accel == ACCEL_SOLVE || (!insist && n < TMT_DAG_MIN_Q))
		return;
	if (!aba_derive(p->m, &p->aba)) {
		if (insist)
			fatal_usage("--accel recursion: model '%s' is not a tree of bodies, each carried "
			            "rigidly by its parent and moved by coordinates of its own (a closed "
			            "loop's coordinates, or a coordinate two branches share)", p->m->name);
		return;
	}
	Node **mq = arena_alloc(sizeof *mq * (size_t)n), **f = arena_alloc(sizeof *f * (size_t)n);
	for (int i = 0; i < n; i++) {
		Node **t = arena_alloc(sizeof *t * (size_t)n);
		for (int k = 0; k < n; k++)
			t[k] = ex_mul(p->ctmt.M[i * n + k], p->aba.qdd[k]);
		Node *r = ex_int(1 + (7 * i + 3) % 9);
		mq[i] = ex_mul(r, ex_addv(t, n));
		f[i] = ex_mul(r, p->ctmt.F[i]);
	}
	if (check_numeric_agree_at(ex_addv(mq, n), ex_addv(f, n), TMT_ACCEL_POINTS) <= 0) {
		if (insist)
			fatal_usage("--accel recursion: model '%s': the recursion's accelerations do not "
			            "solve M qdd = F at random points", p->m->name);
		return;
	}
	Node **both = arena_alloc(sizeof *both * (size_t)(2 * n));
	memcpy(both, p->aba.qdd, sizeof *both * (size_t)n);
	memcpy(both + n, p->aba.pivot, sizeof *both * (size_t)n);
	Node **mf = arena_alloc(sizeof *mf * (size_t)(n * n + n));
	memcpy(mf, p->ctmt.M, sizeof *mf * (size_t)(n * n));
	memcpy(mf + n * n, p->forces_as_derived ? p->tmt.F : p->ctmt.F, sizeof *mf * (size_t)n);
	p->accel_cost[0] = emit_cost(both, 2 * n);
	p->accel_cost[1] = emit_cost(mf, n * n + n) + emit_solve_cost(p->ctmt.M, n);
	p->accel_by_aba = insist || p->accel_cost[0] < p->accel_cost[1];
}

static void run(const void *in, void *out)
{
	const PipeOpts *o = in;
	Pipe *p = out;
	engine_init();
	p->m = o->text ? read_model_text(o->path, o->text, o->len, o->bake, o->nbake)
	               : read_model(o->path, o->bake, o->nbake);
	const Model *m = p->m;
	const Bake *unused = read_unused_bake(m);
	if (unused)
		fatal_usage("--bake: model '%s' has no parameter '%s'", m->name, unused->name);
	ctx_enter(m->name_loc);
	phase(o->dump, "read");
	emit_set_compact(m->dim == 3);
	if (structured_form(o, m)) {
		/* the cells stay as derived, compared by identity.c (canon.c) */
		canon_reset();
		canon_set_structured(1);
	} else if (m->dim == 3) {
		/* the reader's forms were planar ones: a 3-D model's are products (canon.c) */
		canon_reset();
		canon_set_product(1);
	}
	phase(o->dump, canon_structured() ? "(structured form)" : "(canonical form)");
	lagrange_derive(m, &p->lag);
	if (p->lag.T) {
		/* Lagrange's equations taken on the forms (lagrange_on_forms): the cells' forms, T's
		 * and V's are kept, those the derivation went through dropped */
		canon_keep(p->lag.M, m->nq * m->nq);
		canon_keep(p->lag.F, m->nq);
		canon_keep(&p->lag.T, 1);
		canon_keep(&p->lag.V, 1);
		canon_forget();
	}
	eom_measure(&p->lag);
	phase(o->dump, "lagrange");
	tmt_derive(m, &p->tmt);
	eom_measure(&p->tmt);
	phase(o->dump, "tmt");
	/* the derivatives' memo: the phases after it make again the few they take */
	diff_reset();

	canon_sources(m);
	p->clag = eom_copy(&p->lag);
	p->ctmt = eom_copy(&p->tmt);
	eom_canon(&p->clag);
	canon_forget();         /* the two derivations' raw DAGs share little */
	eom_canon(&p->ctmt);
	phase(o->dump, "canon");
	if (o->dump > 1)
		eom_dump(util_deferred(), m, &p->clag);

	event_derive(p->m, &p->clag, &p->ctmt);
	phase(o->dump, "events");
	p->check = check_eoms(&p->lag, &p->tmt, &p->clag, &p->ctmt);
	p->check.events_differ = event_differ(m);
	p->check.differ += p->check.events_differ;
	/* the raw cells' polynomials: what comes next makes again the little it needs */
	canon_forget();
	if (o->check_only) {
		jacobians(o, p);
		tmt_forces(p);
		tmt_accel(o, p);
		return;
	}
	if (p->check.differ)
		warn_at((Loc){&m->src, 0, 0}, "the two derivations differ in %d cells; "
		        "run eomgen --check for the table", p->check.differ);

	if (o->emit) {
		/* M and F are emitted first, so that their errors (a body over the limits) come before
		 * the Jacobians' derivation, and so that the nodes are made in the order that keeps the
		 * files as they were (see emit_methods in eomgen.h). */
		kin_energy(m, &p->lag, &p->kin);
		tmt_forces(p);
		tmt_accel(o, p);
		Eom etmt = p->ctmt;
		if (p->forces_as_derived)
			etmt.F = p->tmt.F;
		if (p->accel_by_aba) {
			etmt.accel = p->aba.qdd;
			etmt.pivot = p->aba.pivot;
		}
		EmitFiles *files = emit_methods(m, &p->clag, &etmt, o->emit);
		phase(o->dump, "emit M, F");
		jacobians(o, p);
		if (p->jcheck.differ)
			warn_at((Loc){&m->src, 0, 0}, "the two derivations' Jacobians differ in %d "
			        "cells; run eomgen --check", p->jcheck.differ);
		kin_derive(m, &p->kin);
		phase(o->dump, "kinematics");
		emit_model(files, m, &p->clag, &p->ctmt, &p->kin, o->emit);
		phase(o->dump, "emit");
		if (o->registry)
			emit_registry(&m->name, 1, o->emit);
	}
	for (int k = 0; k < o->nschedule; k++)
		for (int meth = 0; meth < 2; meth++) {
			const Eom *e = meth ? &p->ctmt : &p->clag;
			Str code = {0};
			OpCount ops = {0};
			cse_emit(&code, e->M, e->n * e->n, "M", &o->schedule[k], &ops);
			cse_emit(&code, e->F, e->n, "F", &o->schedule[k], &ops);
		}
}

/* The one error frame of the engine: an error anywhere below body jumps back here, where the
 * output set staged so far is discarded (no file of it appears) and the engine freed; returns
 * 0, or the error's status. */
static int guarded(void (*body)(const void *, void *), const void *in, void *out)
{
	jmp_buf on_error, *outer = util_on_error;
	util_on_error = &on_error;
	if (setjmp(on_error)) {
		util_on_error = outer;
		out_discard();
		ctx_enter((Loc){0});
		engine_free();
		return util_error_status();
	}
	body(in, out);
	ctx_enter((Loc){0});
	util_on_error = outer;
	util_flush_warnings();
	return 0;
}

int pipeline_run(const PipeOpts *o, Pipe *p)
{
	memset(p, 0, sizeof *p);
	int status = guarded(run, o, p);
	if (status)
		memset(p, 0, sizeof *p);
	return status;
}

typedef struct {
	const char *const *paths;
	int n;
	const EmitOpts *o;
} RegistryJob;

/* The registry names each model by its model line, which must match its file name, so that the
 * runtime's name for models/foo.model is foo. */
static void registry(const void *in, void *out)
{
	const RegistryJob *j = in;
	const char *const *paths = j->paths;
	int n = j->n;
	(void)out;
	const char **names = arena_alloc(sizeof *names * (size_t)(n ? n : 1));
	const char ***syms = arena_alloc(sizeof *syms * (size_t)(n ? n : 1));
	int *nsyms = arena_alloc(sizeof *nsyms * (size_t)(n ? n : 1));
	for (int i = 0; i < n; i++) {
		engine_init();
		Model *m = read_model(paths[i], NULL, 0);
		const char *base = strrchr(paths[i], '/');
		base = base ? base + 1 : paths[i];
		size_t len = strlen(base);
		if (len > 6 && !strcmp(base + len - 6, ".model"))
			len -= 6;
		if (strlen(m->name) != len || strncmp(m->name, base, len))
			fatal_at(m->name_loc, "model '%s' must be in a file named %s.model", m->name,
			         m->name);
		names[i] = arena_strndup(m->name, strlen(m->name));
		nsyms[i] = emit_symbols(m, &syms[i]);
	}
	emit_registry_check(names, paths, (const char *const *const *)syms, nsyms, n);
	emit_registry(names, n, j->o);
}

int pipeline_registry(const char *const *paths, int n, const EmitOpts *o)
{
	RegistryJob j = {paths, n, o};
	int status = guarded(registry, &j, NULL);
	if (!status)
		engine_free();
	return status;
}
