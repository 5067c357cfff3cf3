#!/usr/bin/env python3
"""sympy_peer.py N OUT.c: the benchmark's peer for tests/chain_model.sh N, from SymPy.

The chain of N rods with absolute angles (a length l_i and a mass m_i of its own, inertia
m_i l_i^2 / 12 about the centre, gravity g) by SymPy's KanesMethod, the mass matrix and the
forcing each through sympy.cse and printed with ccode into C functions with eomgen's signatures:

  void peer_mass(const double *q, const double *p, double *M);
  void peer_forces(const double *q, const double *qd, const double *p, const double *u, double *F);

p is ordered as the model's parameters (g, l1, m1, l2, m2, ...).  Prints the seconds SymPy took.
"""
import sys
import time

import sympy as sp
from sympy.physics.mechanics import (KanesMethod, Point, ReferenceFrame, RigidBody,
                                     dynamicsymbols, inertia, msubs)


def chain(n):
    q = dynamicsymbols('th1:%d' % (n + 1))
    w = dynamicsymbols('w1:%d' % (n + 1))
    g = sp.Symbol('g')
    ls = sp.symbols('l1:%d' % (n + 1))
    ms = sp.symbols('m1:%d' % (n + 1))
    N = ReferenceFrame('N')
    O = Point('O')
    O.set_vel(N, 0)
    bodies, loads = [], []
    joint = O
    for i in range(n):
        B = N.orientnew('B%d' % i, 'Axis', [q[i], N.z])
        B.set_ang_vel(N, w[i] * N.z)
        c = joint.locatenew('C%d' % i, -ls[i] / 2 * B.y)
        c.v2pt_theory(joint, N, B)
        nxt = joint.locatenew('P%d' % i, -ls[i] * B.y)
        nxt.v2pt_theory(joint, N, B)
        I = inertia(B, 0, 0, ms[i] * ls[i] ** 2 / 12)
        bodies.append(RigidBody('R%d' % i, c, B, ms[i], (I, c)))
        loads.append((c, -ms[i] * g * N.y))
        joint = nxt
    kd = [q[i].diff() - w[i] for i in range(n)]
    km = KanesMethod(N, q_ind=q, u_ind=w, kd_eqs=kd)
    km.kanes_equations(bodies, loads)
    params = [g]
    for i in range(n):
        params += [ls[i], ms[i]]
    return q, w, params, km.mass_matrix, km.forcing


def function(name, args, outname, exprs, subs):
    repl, red = sp.cse(exprs)
    lines = ['void %s(%s)' % (name, args), '{']
    for s, e in repl:
        lines.append('\tconst double %s = %s;' % (s, sp.ccode(e.xreplace(subs))))
    for i, e in enumerate(red):
        lines.append('\t%s[%d] = %s;' % (outname, i, sp.ccode(e.xreplace(subs))))
    lines.append('}')
    return '\n'.join(lines) + '\n'


def main():
    n, out = int(sys.argv[1]), sys.argv[2]
    t0 = time.time()
    q, w, params, M, F = chain(n)
    Q = [sp.Symbol('q[%d]' % i) for i in range(n)]
    W = [sp.Symbol('qd[%d]' % i) for i in range(n)]
    P = [sp.Symbol('p[%d]' % i) for i in range(len(params))]
    M = msubs(M, dict(zip(q, Q)), dict(zip(w, W)))
    F = msubs(F, dict(zip(q, Q)), dict(zip(w, W)))
    subs = dict(zip(params, P))
    text = ['/* SymPy %s KanesMethod + cse + ccode: chain%d (tests/bench/sympy_peer.py) */' %
            (sp.__version__, n), '#include <math.h>', '',
            'void peer_mass(const double *q, const double *p, double *M);',
            'void peer_forces(const double *q, const double *qd, const double *p, '
            'const double *u, double *F);', '']
    text.append(function('peer_mass', 'const double *q, const double *p, double *M', 'M',
                         list(M), subs))
    text.append(function('peer_forces', 'const double *q, const double *qd, const double *p, '
                         'const double *u, double *F', 'F', list(F), subs))
    src = '\n'.join(text)
    src = src.replace('const double *q, const double *qd, const double *p, '
                      'const double *u, double *F)\n{', 'const double *q, const double *qd, '
                      'const double *p, const double *u, double *F)\n{\n\t(void)u;', 1)
    with open(out, 'w') as f:
        f.write(src)
    print('%.1f' % (time.time() - t0))


main()
