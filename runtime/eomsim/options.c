/*
 * options.c: eomsim's option table (options.h): each option's name, what it takes, its line
 * of --help and its paragraph of eomsim(1).
 *
 * Requires: opttab.h's conventions for the man text (troff; a '-' that begins a word is
 * written as troff's minus by opt_man).  Produces: sim_options.  Breaks: nothing.
 */
#include "options.h"

#define FLAG(n, h, m) {.name = n, .help = h, .man = m}
#define VALUE(n, a, h, m) {.name = n, .arg = a, .value = 1, .help = h, .man = m}
#define JOINED(n, a) {.name = n, .arg = a, .value = 1, .joined = 1}

/* ORDER: SimOpt in options.h. */
const OptSpec sim_options[SO_COUNT] = {
	[SO_METHOD] = VALUE("--method", "lagrange|tmt|both",
		"derivation to integrate (default both)",
		"The derivation to integrate (default both: both are integrated and their largest "
		"difference at every output time is reported)."),
	[SO_T_END] = VALUE("--t-end", "T",
		"final time (default 1)",
		"The final time (default 1)."),
	[SO_EVERY] = VALUE("--every", "H",
		"output interval (default 0.01)",
		"The output interval (default 0.01)."),
	[SO_Q0] = JOINED("--q0", "v,v,..."),
	[SO_QD0] = VALUE("--qd0", "v,v,...",
		"initial state (default: the model's, else 0)",
		"The initial coordinates and velocities (default: the model's, else 0)."),
	[SO_SET] = VALUE("--set", "name=value[,...]",
		"parameters and inputs by name",
		"Parameters and inputs by name (defaults: the model's; an input without one is 0)."),
	[SO_INPUT] = VALUE("--input", "NAME=EXPR|FILE.csv",
		"an input computed from t, q, qd, p, or a t,value table",
		"The input NAME as an expression of t, the coordinates, their velocities (theta_dot "
		"for theta) and the parameters, evaluated at every right-hand side: "
		"--input 'push=-40*(theta - pi) - 8*theta_dot' is a feedback law, "
		"--input 'Qa=0.5*sin(3*t)' a drive; an error in it is at --input NAME:1:COL, with "
		"the text and a caret.  Or, for a \\fIFILE\\fB.csv\\fR, a table of t,value lines (times "
		"increasing, a first line that is not all numbers a header), interpolated linearly, "
		"which must cover 0 to --t-end: a regular file or a pipe of at most 64 MiB, read "
		"whole, lines of any length; a field that is not a finite decimal number, a NUL byte "
		"or a time that does not increase is an error naming \\fIFILE\\fB:\\fILINE\\fR before "
		"the run.  Repeatable, one input each."),
	[SO_INTEGRATOR] = VALUE("--integrator", "cvode|rk4",
		"(default cvode when built with SUNDIALS)",
		"The integrator: CVODE (default, when built with SUNDIALS) or the built-in fixed-step "
		"RK4."),
	[SO_RTOL] = JOINED("--rtol", "R"),
	[SO_ATOL] = VALUE("--atol", "A",
		"CVODE tolerances (default 1e-10, 1e-12)",
		"CVODE's tolerances (default 1e-10, 1e-12)."),
	[SO_LMM] = VALUE("--lmm", "adams|bdf",
		"CVODE multistep method (default adams)",
		"CVODE's multistep method (default adams)."),
	[SO_STEP] = VALUE("--step", "H",
		"RK4 step (default min(every, 1e-3))",
		"RK4's largest step (default min(every, 1e-3)): each output interval is cut into equal "
		"steps no longer than \\fIH\\fR, and the banner says the step taken; more than 10^9 "
		"steps is refused."),
	[SO_STEPS] = VALUE("--steps", "N",
		"models with events: stop after N events (default\n"
		"--t-end N * step time when --t-end is not given)",
		"For a model with events: stop after N events (a whole number from 1 to 1e9), or at "
		"--t-end if that comes first.  Without --t-end the run ends at N times the step time "
		"limit, but after at most 1e6 output intervals of --every; a warning says so when "
		"that comes first.  A model without events refuses it."),
	[SO_STEP_TIME] = VALUE("--step-time", "MAX",
		"models with events: a step longer than MAX seconds\n"
		"is a fall (default 10; with --gait or --sweep 30)",
		"For a model with events: a step (the time from the start or the latest event to the "
		"next one) longer than MAX seconds is a fall, which ends the run (default 10).  So is "
		"a body's centre of mass reaching the ground.  With --gait or --sweep it bounds each "
		"step of the step-to-step map (default 30): a longer step is the map failing there."),
	[SO_CSV] = VALUE("--csv", "FILE",
		"write t,q,qd,T,V rows (with both: FILE and FILE_tmt; -: stdout)",
		"Write rows t, q, qd, T, V after a header line, the last at exactly --t-end (with both "
		"methods: \\fIFILE\\fR and \\fIFILE\\fR with _tmt before its extension).  A model with "
		"events adds the columns event, origin_x, origin_y: event is empty on the rows at the "
		"output times and names the event on two rows at the same t for each event, the "
		"state and origin just before the reset, then just after; origin_x, origin_y are the "
		"origin's position in the world.  A failed integration still writes the rows up to "
		"the failure and says the file is incomplete.  With --sweep: the continued gait's "
		"table in \\fIFILE\\fR, the bifurcation diagram's points in \\fIFILE\\fR with _bif "
		"before its extension."),
	[SO_PLOT] = VALUE("--plot", "FILE.png",
		"draw q, qd and the energy balance of every method",
		"Draw q, qd and the energy with gnuplot: one panel per kind of coordinate with its "
		"unit, Lagrange solid and TMT dashed, and the energy panel: T+V\\-E0, W (the work of "
		"the damping, forces and inputs, integrated with the state) and the balance "
		"T+V\\-E0\\-W.  With --sweep: the bifurcation diagram."),
	[SO_STRIP] = VALUE("--strip", "FILE.png",
		"snapshots of the mechanism evenly over the run",
		"A strip of stick figures: snapshots of the mechanism evenly over the whole run, on a "
		"ground line (a 3-D model projected by --view, on a grid)."),
	[SO_SNAPSHOTS] = VALUE("--snapshots", "N",
		"the strip's number of snapshots (default 8)",
		"The strip's number of snapshots, a whole number from 2 up (default 8), whatever "
		"--every is."),
	[SO_ANIMATE] = VALUE("--animate", "FILE.gif",
		"an animation in real time (gnuplot's animated GIF)",
		"An animation of the mechanism in real time, gnuplot's animated GIF (a frame every "
		"0.04 s; past 750 frames a longer interval)."),
	[SO_VIEW] = VALUE("--view", "iso|xz|yz|xy",
		"a 3-D model's projection in the pictures (default iso)",
		"How --strip and --animate project a 3-D model: iso (default), the isometric view "
		"from (1, 1, 1) with x to the lower left, y to the lower right and z up; xz, yz or xy, "
		"onto the plane of those two world axes (seen from \\-y, +x and +z).  The ground is "
		"drawn as a grid, each body with an orientation as its axes (x red, y green, z blue).  "
		"A planar model is drawn in its own plane: --view is an error there."),
	[SO_PLOT_SCRIPT] = VALUE("--plot-script", "FILE",
		"also write the gnuplot scripts of the pictures",
		"Also write the gnuplot scripts of the pictures (--plot, --strip, --animate) to "
		"\\fIFILE\\fR."),
	[SO_JACOBIAN] = VALUE("--jacobian", "analytic|fd",
		"CVODE's Jacobian: the model's (default) or difference\n"
		"quotients",
		"CVODE's Jacobian: the model's generated one (default; the statistics say "
		"\\fIanalytic Jacobian\\fR) or CVODE's difference quotients.  A model with constraints "
		"always gets difference quotients (the generated code has no second derivatives of "
		"the constraints), and its statistics say so."),
	[SO_LINEARIZE] = FLAG("--linearize",
		"A, B, eigenvalues, equilibrium and controllability at\n"
		"the initial state, instead of a simulation (with\n"
		"--sweep NAME=FROM:TO:STEP: the eigenvalues along it)",
		"Instead of a simulation: A and B of xdot = f(x, u) at the initial state and inputs, "
		"the eigenvalues of A (LAPACK dgeev), whether the state is an equilibrium (every "
		"|xdot| at most 1e-9), the rank of [B, AB, ...] with its tolerance, and whether "
		"(A, B) is stabilisable (the PBH test).  The first method of --method is used.  For a "
		"model without constraints x = (q, qd), from the generated Jacobians.  For a model "
		"with constraints x holds the independent coordinates and their speeds (--independent), "
		"the dependent ones following on the constraints: the reduced dynamics, differentiated "
		"by Ridders' extrapolation of central differences, every perturbed state made "
		"consistent (the text gives the error estimate); a state off the constraints is "
		"projected first, the dependent coordinates solved from the independent ones, with a "
		"warning.  With velocity constraints x holds the independent coordinates and the "
		"independent speeds, by pivoting on [Phi_q; A] (the rates of --states and of the "
		"velocities lines kept independent where the constraints allow), the other rates "
		"following from the constraints; without --qd0 the state is the velocities lines' "
		"(the rates left out solved), re-evaluated at every value of a sweep.  "
		"At a state that is not an equilibrium, the cyclic coordinates (the "
		"equations do not depend on them: their columns of A zero) are left out of x, their "
		"speeds kept, so that a steady motion has its eigenvalues (--states chooses instead).  "
		"With --sweep \\fINAME\\fB=\\fIFROM\\fB:\\fITO\\fB:\\fISTEP\\fR: A's "
		"eigenvalues at every value of the parameter (sorted by real part, then imaginary), "
		"their table with --csv (columns NAME, re1, im1, ...), a plot of their real and "
		"imaginary parts against the parameter with --plot, the JSON key sweep with --json, "
		"and the stable intervals, where every eigenvalue has a negative real part, each end "
		"refined by bisection to 1e-10 of the parameter (an end at FROM or TO is the sweep's)."),
	[SO_INDEPENDENT] = VALUE("--independent", "NAMES",
		"with --linearize, a model with constraints: its\n"
		"independent coordinates (default: by pivoting on Phi_q)",
		"With --linearize, for a model with constraints: the independent coordinates, "
		"comma-separated, as many as its degrees of freedom (default: those that QR with "
		"column pivoting of Phi_q at the state leaves, LAPACK dgeqp3).  Phi_q restricted to the "
		"others must be invertible at the state, else an error names them."),
	[SO_STATES] = VALUE("--states", "NAMES",
		"with --linearize: the coordinates kept in x, each with\n"
		"its speed (default: all but the cyclic ones off an\n"
		"equilibrium)",
		"With --linearize: the coordinates kept in x, comma-separated, each with its speed "
		"(--states phi,delta: x = (phi, delta, phi_dot, delta_dot)); each must be independent "
		"(with velocity constraints, its speed too).  "
		"The others are held at the state; when they enter the kept states' equations, a "
		"warning says so."),
	[SO_JSON] = VALUE("--json", "FILE",
		"with --linearize, --gait or --sweep: also as JSON (-: stdout)",
		"With --linearize: one JSON object with the fields model, method, q, qd (the state "
		"linearized about, on the constraints), u, states (the names of x's components), A, "
		"B, eigenvalues ([re, im] pairs) and equilibrium; with --sweep also sweep: parameter, "
		"values, eigenvalues (per value, [re, im] pairs) and stable_intervals ([from, to] "
		"pairs).  With --gait: one object with model, "
		"event, q, qd, period, step_length, eigenvalues and stable.  With --sweep: the whole "
		"sweep, model, event, parameter, the points (each value's gait, or found: false and "
		"the reason) and the diagram.  Numbers are written with %.17g, and one that is not "
		"finite as null."),
	[SO_GAIT] = FLAG("--gait",
		"models with events: the period-one gait (Newton on the\n"
		"step-to-step map), its period, step length, eigenvalues",
		"For a model with events, instead of a simulation: a period-one gait, a state just "
		"after the event (--event) that the next firing of the same event brings back to "
		"itself, found by Newton's method on the step-to-step map from the initial state "
		"(--q0, --qd0); prints it, its period, step length, the eigenvalues of the map on the "
		"section and whether it is stable.  With both methods it is found by each, and their "
		"difference printed.  No fixed point, or a map that fails, is an error (status 1) that "
		"says which."),
	[SO_EVENT] = VALUE("--event", "NAME",
		"with --gait or --sweep: the step's event (default: first)",
		"With --gait or --sweep: the event that ends a step (default: the model's first)."),
	[SO_SWEEP] = VALUE("--sweep", "NAME=FROM:TO:STEP",
		"the gait continued over a parameter, and the brute-force\n"
		"bifurcation diagram (--csv FILE: the gaits, FILE_bif: the\n"
		"diagram's points; --plot FILE.png: the diagram;\n"
		"--json FILE: all of it)",
		"For a model with events, instead of a simulation: the gait of --gait continued over "
		"the parameter \\fINAME\\fR from \\fIFROM\\fR to \\fITO\\fR in steps of \\fISTEP\\fR "
		"(each solution starts the next; a value where it is lost says why), then a "
		"brute-force bifurcation diagram: at every value, 300 steps from the gait moved by "
		"1e-3, the last 32 steps' periods recorded, the values on every core online.  One "
		"method is used (Lagrange unless --method tmt).  Progress goes to stderr (redrawn in "
		"place on a terminal, else a line per value), none under --quiet.  Its files are "
		"--csv, --plot and --json, one output set: a sweep that finds no gait writes none."),
	[SO_GAIT_BUDGET] = VALUE("--gait-budget", "S",
		"with --gait or --sweep: the CPU seconds of each gait\n"
		"search and each value's brute force (default 60; a\n"
		"step of the map at most a tenth of it)",
		"With --gait or --sweep: the CPU seconds (of its thread) that each gait search may "
		"take, and each sweep value's search and brute force each (default 60); one step of "
		"the map may take a tenth of it.  A search that spends it stops: --gait fails with "
		"the reason, a sweep reports the value lost with the reason (found: false in its "
		"JSON), or its brute force stopped."),
	[SO_GAIT_EVALS] = VALUE("--gait-evals", "N",
		"with --gait or --sweep: the map evaluations of each\n"
		"gait search (default 100000)",
		"With --gait or --sweep: the map evaluations that each gait search may make (default "
		"100000), spent as the CPU time is."),
	[SO_LQR_Q] = JOINED("--lqr-q", "v,..."),
	[SO_LQR_R] = VALUE("--lqr-r", "v,...",
		"with --linearize: the LQR gain for these diagonal\n"
		"weights of the state (q then qd) and the inputs",
		"With --linearize: the diagonals of the LQR weights of the state (2NQ values) and of "
		"the inputs (NU values); prints K (u = -K x) from the continuous algebraic Riccati "
		"equation (Schur method), the closed loop's eigenvalues (an error when one is not "
		"stable) and K as a C array.  An error, with no gain, when (A, B) is not stabilisable "
		"(naming the mode no input moves) or the model has no inputs.  Stable means a real "
		"part below -1e-7 times the matrix's 1-norm."),
	[SO_QUIET] = FLAG("--quiet",
		"print nothing but errors",
		"Print nothing but errors; gnuplot's warnings are kept and shown only when gnuplot "
		"fails."),
	[SO_CC] = JOINED("--cc", "CMD"),
	[SO_CFLAGS] = VALUE("--cflags", "FLAGS",
		"compile a model file with these (default cc, -O2;\n"
		"split at white space, no shell)",
		"The C compiler for a model file (default \\fBcc\\fR) and its flags (default "
		"\\fB-O2\\fR; \\fB-fPIC -shared\\fR are always added), each split at white space into "
		"the compiler's arguments and run without a shell (no quoting, no $, ; or globs).  A "
		"compiler that fails is reported with its exit status or signal, and flags that leave "
		"no loadable object are an error naming --cc and --cflags."),
	[SO_NO_CACHE] = FLAG("--no-cache",
		"build a model file afresh, keep nothing (a cache not\n"
		"yours alone is never used: a warning, then the same)\n"
		"(cache: $XDG_CACHE_HOME/eomgen or ~/.cache/eomgen,\n"
		"at most $EOMSIM_CACHE_SIZE bytes, default 256M)",
		"Generate and compile the model file afresh in a temporary folder, removed once "
		"loaded; the cache is neither read nor written.  A cache that is not yours alone (its "
		"folder, an entry, its key or its model.so owned by another user or writable by "
		"others, or a model.so that does not match its key) is never used: a warning names "
		"it, and the run goes on as with --no-cache."),
	[SO_LIST] = FLAG("--list",
		"the models of this build",
		"The models built into this program."),
	[SO_VERSION] = FLAG("--version",
		"the version",
		"Print the version and exit."),
	[SO_HELP] = {.name = "--help", .alias = "-h",
		.help = "this text",
		.man = "Print the options and exit."},
	[SO_MAN] = FLAG("--man",
		"the options in troff, as in eomsim(1)",
		"Print this section of the manual page, OPTIONS, in troff and exit: the build makes "
		"the page from it, so that the page and --help list the same options."),
};
