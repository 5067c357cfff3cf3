#!/usr/bin/env python3
"""sympy_peer.py N|iN|sN OUT.c: the benchmark's peer for tests/chain_model.sh N, given iN for
tests/chain_model.sh N same, given sN for tests/spatial_chain_model.sh N, from SymPy.

The chain of N rods with absolute angles (a length l_i and a mass m_i of its own, inertia
m_i l_i^2 / 12 about the centre, gravity g; or one l and one m for all), or the spatial chain of N rods on universal joints
(each frame by ReferenceFrame.orient_axis about its parent's x, then about that frame's y;
inertia m_i l_i^2 / 12, m_i l_i^2 / 12, m_i l_i^2 / 200), by SymPy's KanesMethod with the
generalized speeds the coordinates' rates, the mass matrix and the forcing each through
sympy.cse and printed with ccode into C functions with eomgen's signatures, and both through one
cse into a third:

  void peer_mass(const double *q, const double *p, double *M);
  void peer_forces(const double *q, const double *qd, const double *p, const double *u, double *F);
  void peer_dynamics(const double *q, const double *qd, const double *p, const double *u,
                     double *M, double *F);

p is ordered as the model's parameters (g, l1, m1, l2, m2, ..., or g, l, m); q as its coordinates (a1, b1,
a2, b2, ... in the spatial chain).  Prints the seconds SymPy took for the first two.
"""
import sys
import time

import sympy as sp
from sympy.physics.mechanics import (KanesMethod, Point, ReferenceFrame, RigidBody,
                                     dynamicsymbols, inertia, msubs)


def chain(n, same=False):
    q = dynamicsymbols('th1:%d' % (n + 1))
    w = dynamicsymbols('w1:%d' % (n + 1))
    g = sp.Symbol('g')
    if same:
        ls, ms = [sp.Symbol('l')] * n, [sp.Symbol('m')] * n
    else:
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
    params = [g, ls[0], ms[0]] if same else [g]
    for i in range(0 if same else n):
        params += [ls[i], ms[i]]
    return q, w, params, km.mass_matrix, km.forcing


def spatial(n):
    q, w = [], []
    for i in range(1, n + 1):
        q += dynamicsymbols('a%d b%d' % (i, i))
        w += dynamicsymbols('ua%d ub%d' % (i, i))
    g = sp.Symbol('g')
    ls = sp.symbols('l1:%d' % (n + 1))
    ms = sp.symbols('m1:%d' % (n + 1))
    N = ReferenceFrame('N')
    O = Point('O')
    O.set_vel(N, 0)
    bodies, loads = [], []
    joint, parent = O, N
    for i in range(n):
        A = ReferenceFrame('A%d' % i)
        A.orient_axis(parent, parent.x, q[2 * i])
        B = ReferenceFrame('B%d' % i)
        B.orient_axis(A, A.y, q[2 * i + 1])
        c = joint.locatenew('C%d' % i, -ls[i] / 2 * B.z)
        c.v2pt_theory(joint, N, B)
        nxt = joint.locatenew('P%d' % i, -ls[i] * B.z)
        nxt.v2pt_theory(joint, N, B)
        I = inertia(B, ms[i] * ls[i] ** 2 / 12, ms[i] * ls[i] ** 2 / 12, ms[i] * ls[i] ** 2 / 200)
        bodies.append(RigidBody('R%d' % i, c, B, ms[i], (I, c)))
        loads.append((c, -ms[i] * g * N.z))
        joint, parent = nxt, B
    kd = [q[i].diff() - w[i] for i in range(2 * n)]
    km = KanesMethod(N, q_ind=q, u_ind=w, kd_eqs=kd)
    km.kanes_equations(bodies, loads)
    params = [g]
    for i in range(n):
        params += [ls[i], ms[i]]
    return q, w, params, km.mass_matrix, km.forcing


def function(name, args, outs, subs):
    """outs: (array name, expressions) pairs, all through one cse"""
    exprs = [e for _, es in outs for e in es]
    repl, red = sp.cse(exprs)
    lines = ['void %s(%s)' % (name, args), '{']
    for s, e in repl:
        lines.append('\tconst double %s = %s;' % (s, sp.ccode(e.xreplace(subs))))
    k = 0
    for outname, es in outs:
        for i in range(len(es)):
            lines.append('\t%s[%d] = %s;' % (outname, i, sp.ccode(red[k].xreplace(subs))))
            k += 1
    lines.append('}')
    return '\n'.join(lines) + '\n'


def main():
    arg, out = sys.argv[1], sys.argv[2]
    t0, c0 = time.time(), time.process_time()
    if arg.startswith('s'):
        n, name = int(arg[1:]), 'schain' + arg[1:]
        q, w, params, M, F = spatial(n)
    elif arg.startswith('i'):
        n, name = int(arg[1:]), 'ichain' + arg[1:]
        q, w, params, M, F = chain(n, same=True)
    else:
        n, name = int(arg), 'chain' + arg
        q, w, params, M, F = chain(n)
    Q = [sp.Symbol('q[%d]' % i) for i in range(len(q))]
    W = [sp.Symbol('qd[%d]' % i) for i in range(len(q))]
    P = [sp.Symbol('p[%d]' % i) for i in range(len(params))]
    M = msubs(M, dict(zip(q, Q)), dict(zip(w, W)))
    F = msubs(F, dict(zip(q, Q)), dict(zip(w, W)))
    subs = dict(zip(params, P))
    text = ['/* SymPy %s KanesMethod + cse + ccode: %s (tests/bench/sympy_peer.py) */' %
            (sp.__version__, name), '#include <math.h>', '',
            'void peer_mass(const double *q, const double *p, double *M);',
            'void peer_forces(const double *q, const double *qd, const double *p, '
            'const double *u, double *F);',
            'void peer_dynamics(const double *q, const double *qd, const double *p, '
            'const double *u, double *M, double *F);', '']
    text.append(function('peer_mass', 'const double *q, const double *p, double *M',
                         [('M', list(M))], subs))
    text.append(function('peer_forces', 'const double *q, const double *qd, const double *p, '
                         'const double *u, double *F', [('F', list(F))], subs))
    # the time reported is that of the two functions SymPy's users print; the third, for the
    # comparison of one cse over both, is not counted
    wall, cpu = time.time() - t0, time.process_time() - c0
    text.append(function('peer_dynamics', 'const double *q, const double *qd, const double *p, '
                         'const double *u, double *M, double *F',
                         [('M', list(M)), ('F', list(F))], subs))
    src = '\n'.join(text)
    src = src.replace('const double *u, double *F)\n{', 'const double *u, double *F)\n{\n\t(void)u;')
    src = src.replace('const double *u, double *M, double *F)\n{',
                      'const double *u, double *M, double *F)\n{\n\t(void)u;')
    with open(out, 'w') as f:
        f.write(src)
    print('%.1f s wall, %.1f s CPU' % (wall, cpu))


main()
