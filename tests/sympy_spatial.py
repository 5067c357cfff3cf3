#!/usr/bin/env python3
"""Optional cross-check of 3-D (spatial) models: each model derived twice by SymPy from the model
text, the two references compared with each other, then with the generated C at random states.

usage: sympy_spatial.py GENERATED_DIR MODEL...
       sympy_spatial.py - MODEL...          (the two references only: no generated code)

Requires: python3; SymPy (sympy.physics.mechanics) for anything but the 'skipped' line; cc for
  the comparison with the generated code.  Reads the model statements coordinates, parameters,
  inputs (NAME=DEFAULT), let, body NAME mass EXPR [inertia IXX, IYY, IZZ[, IXY, IYZ, IZX]] with
  its lines R = ROTATION, pos = VECTOR or x = / y = / z =, point NAME with the same position
  lines, gravity GX, GY, GZ, load BODY FX, FY, FZ[, TX, TY, TZ], force COORD EXPR, potential
  EXPR; constraint, ground, event, impact and set lines are read past (they do not enter M and
  F).  A planar model (no body or point has z, pos or R) is read as today's language: phi and a
  scalar inertia are a rotation rotz(phi) with Izz = inertia, gravity GX, GY and load FX, FY[,
  TAU] are in the plane z = 0; so the shipped planar models test this script's own C half.
Produces: on stdout, per model NAME, exactly the lines
    ok|not ok NAME-reference   KanesMethod and an independent Lagrange derivation agree
    ok|not ok NAME-lagrange    the generated NAME_lagrange_mass/_forces agree with the reference
    ok|not ok NAME-tmt         the same for NAME_tmt_mass/_forces
  (the last two only with a GENERATED_DIR), the worst errors on stderr indented by two spaces,
  and exit status 1 when any case failed; without SymPy the one line
  'skipped sympy-spatial (REASON)' and status 0.  Each comparison is at 20 random states
  (q in [-1.5, 1.5], qd in [-2, 2], p in [0.5, 2], u in [-1, 1], t in [0, 5]); the error of M
  (of F) is measured relative to the largest entry of the reference's M (F), bound 1e-10.
Breaks: nothing; it writes only in a temporary folder.

Conventions (the model language's): rotx/roty/rotz(a) are active rotations, world from body,
rotz(a) = [[cos a, -sin a, 0], [sin a, cos a, 0], [0, 0, 1]]; rot(NX, NY, NZ, a) is Rodrigues'
R = I + sin a [n]x + (1 - cos a) [n]x^2 about the unit axis n; the inertia's entries are about
the centre of mass in body axes, as sympy.physics.mechanics.inertia(B, ixx, iyy, izz, ixy, iyz,
izx) takes them; loads are world-frame forces at the centre of mass and world-frame torques.
"""
import ctypes
import os
import random
import re
import subprocess
import sys
import tempfile

try:
    import sympy as sp
    from sympy.physics.mechanics import (KanesMethod, Particle, Point, ReferenceFrame,
                                         RigidBody, dynamicsymbols, inertia)
except ImportError as e:            # the suite counts this as a skip, not a failure
    print("skipped sympy-spatial (python3 module sympy not importable: %s)" % e)
    sys.exit(0)

TOL = 1e-10
STATES = 20
T_SYM = dynamicsymbols._t          # the model's time t, shared with KanesMethod


class ModelError(Exception):
    pass


# ---- values: scalars are SymPy expressions; vectors and rotations are tagged matrices ----
class Vec:
    def __init__(self, m):
        self.m = sp.Matrix(m).reshape(3, 1)


class Rot:
    """m: the matrix; f: its factors (unit axis, angle), left to right, kept so that the
    references can chain frames (KanesMethod) and angular velocities (Lagrange) factor by
    factor instead of differentiating one large product."""

    def __init__(self, m, f):
        self.m = sp.Matrix(m)
        self.f = list(f)


def is_scalar(v):
    return not isinstance(v, (Vec, Rot))


def rotx(a):
    c, s = sp.cos(a), sp.sin(a)
    return Rot([[1, 0, 0], [0, c, -s], [0, s, c]], [((1, 0, 0), a)])


def roty(a):
    c, s = sp.cos(a), sp.sin(a)
    return Rot([[c, 0, s], [0, 1, 0], [-s, 0, c]], [((0, 1, 0), a)])


def rotz(a):
    c, s = sp.cos(a), sp.sin(a)
    return Rot([[c, -s, 0], [s, c, 0], [0, 0, 1]], [((0, 0, 1), a)])


def rot_axis(nx, ny, nz, a):
    n2 = sp.nsimplify(nx * nx + ny * ny + nz * nz)
    if n2.free_symbols or abs(float(n2) - 1) > 1e-12:
        raise ModelError("rot(): the axis (%s, %s, %s) is not a constant unit vector" % (nx, ny, nz))
    k = sp.Matrix([[0, -nz, ny], [nz, 0, -nx], [-ny, nx, 0]])
    return Rot(sp.eye(3) + sp.sin(a) * k + (1 - sp.cos(a)) * k * k, [((nx, ny, nz), a)])


# ---- the expression parser: the model language's grammar, with vectors and rotations ----
TOKEN = re.compile(r"\s*(?:(\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)|([A-Za-z_]\w*)|(.))")


def tokenize(text):
    out, pos = [], 0
    text = text.rstrip()
    while pos < len(text):
        mt = TOKEN.match(text, pos)
        if not mt:
            break
        pos = mt.end()
        if mt.group(1):
            out.append(("num", mt.group(1)))
        elif mt.group(2):
            out.append(("name", mt.group(2)))
        elif mt.group(3) and not mt.group(3).isspace():
            out.append(("op", mt.group(3)))
    return out


class Parser:
    """expr := term (+|- term)*; term := unary (*|/ unary)*; unary := - unary | power;
    power := postfix [^ unary] (right-associative, -x^2 = -(x^2)); postfix := primary [. NAME];
    primary := NUMBER | NAME | NAME(args) | (expr) | (expr, expr, expr)."""

    def __init__(self, model, text, velocities):
        self.md, self.toks, self.i, self.vel = model, tokenize(text), 0, velocities

    def peek(self):
        return self.toks[self.i] if self.i < len(self.toks) else ("end", "")

    def take(self, val=None):
        tok = self.peek()
        if val is not None and tok[1] != val:
            raise ModelError("expected '%s', found '%s'" % (val, tok[1]))
        self.i += 1
        return tok

    def list(self):
        vals = [self.expr()]
        while self.peek()[1] == ",":
            self.take()
            vals.append(self.expr())
        if self.peek()[0] != "end":
            raise ModelError("unexpected '%s'" % self.peek()[1])
        return vals

    def expr(self):
        v = self.term()
        while self.peek()[1] in ("+", "-"):
            op = self.take()[1]
            w = self.term()
            v = add(v, w if op == "+" else neg(w))
        return v

    def term(self):
        v = self.unary()
        while self.peek()[1] in ("*", "/"):
            op = self.take()[1]
            w = self.unary()
            v = mul(v, w) if op == "*" else div(v, w)
        return v

    def unary(self):
        if self.peek()[1] == "-":
            self.take()
            return neg(self.unary())
        if self.peek()[1] == "+":
            self.take()
            return self.unary()
        return self.power()

    def power(self):
        v = self.postfix()
        if self.peek()[1] == "^":
            self.take()
            e = self.unary()
            if not (is_scalar(v) and is_scalar(e)):
                raise ModelError("'^' of a vector or rotation")
            v = v ** e
        return v

    def postfix(self):
        v = self.primary()
        return v

    def primary(self):
        kind, val = self.take()
        if kind == "num":
            return sp.Rational(val)
        if val == "(":
            vals = [self.expr()]
            while self.peek()[1] == ",":
                self.take()
                vals.append(self.expr())
            self.take(")")
            if len(vals) == 1:
                return vals[0]
            if len(vals) != 3 or not all(is_scalar(x) for x in vals):
                raise ModelError("a vector is (EX, EY, EZ) of three scalars")
            return Vec(vals)
        if kind != "name":
            raise ModelError("unexpected '%s'" % val)
        if self.peek()[1] == ".":
            self.take()
            field = self.take()[1]
            return self.md.member(val, field)
        if self.peek()[1] == "(":
            self.take()
            args = []
            if self.peek()[1] != ")":
                args.append(self.expr())
                while self.peek()[1] == ",":
                    self.take()
                    args.append(self.expr())
            self.take(")")
            return self.call(val, args)
        return self.md.lookup(val)

    def call(self, f, args):
        one = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "exp": sp.exp, "log": sp.log,
               "sqrt": sp.sqrt, "abs": sp.Abs, "sign": sp.sign,
               "rotx": rotx, "roty": roty, "rotz": rotz}
        two = {"min": sp.Min, "max": sp.Max, "atan2": sp.atan2}
        if f in one and len(args) == 1 and is_scalar(args[0]):
            return one[f](args[0])
        if f in two and len(args) == 2 and all(is_scalar(a) for a in args):
            return two[f](*args)
        if f == "rot" and len(args) == 4 and all(is_scalar(a) for a in args):
            return rot_axis(*args)
        if f == "cross" and len(args) == 2 and all(isinstance(a, Vec) for a in args):
            return Vec(args[0].m.cross(args[1].m))
        if f == "dot" and len(args) == 1:
            if not self.vel:
                raise ModelError("dot() outside force and load lines")
            return self.md.time_derivative(args[0])
        raise ModelError("%s() with these arguments is not part of the language" % f)


def add(a, b):
    if is_scalar(a) and is_scalar(b):
        return a + b
    if isinstance(a, Vec) and isinstance(b, Vec):
        return Vec(a.m + b.m)
    raise ModelError("'+' or '-' of a scalar and a vector, or of a rotation")


def neg(a):
    if is_scalar(a):
        return -a
    if isinstance(a, Vec):
        return Vec(-a.m)
    raise ModelError("'-' of a rotation")


def mul(a, b):
    if is_scalar(a) and is_scalar(b):
        return a * b
    if is_scalar(a) and isinstance(b, Vec):
        return Vec(a * b.m)
    if isinstance(a, Vec) and is_scalar(b):
        return Vec(a.m * b)
    if isinstance(a, Rot) and isinstance(b, Rot):
        return Rot(a.m * b.m, a.f + b.f)
    if isinstance(a, Rot) and isinstance(b, Vec):
        return Vec(a.m * b.m)
    raise ModelError("'*' of these operands (a rotation only multiplies a rotation or a vector)")


def div(a, b):
    if not is_scalar(b):
        raise ModelError("'/' by a vector or rotation")
    if is_scalar(a):
        return a / b
    if isinstance(a, Vec):
        return Vec(a.m / b)
    raise ModelError("'/' of a rotation")


# ---- the model ----
class Model:
    def __init__(self, path):
        self.path = path
        self.name = None
        self.q, self.qd, self.p, self.u = [], [], [], []
        self.defaults = {}
        self.env = {"pi": sp.pi, "t": T_SYM}
        self.bodies = []           # dicts: name, mass, I (3x3 or None), R (Matrix or None), pos, lines
        self.points = {}
        self.by_name = {}
        self.force = {}            # coordinate name -> generalized force expression
        self.V = sp.Integer(0)
        self.raw_gravity = None    # the value lists, read once the model is known to be 3-D or planar
        self.raw_loads = []
        self.spatial = False
        self.cur = None
        self.read()

    # names and members
    def lookup(self, n):
        if n == "R" and self.cur is not None and self.cur.get("R") is not None:
            return Rot(self.cur["R"], self.cur["Rf"])      # inside a body's lines, R is that body's orientation
        if n in self.env:
            return self.env[n]
        raise ModelError("unknown name '%s'" % n)

    def member(self, n, field):
        b = self.by_name.get(n)
        if b is None:
            raise ModelError("'%s' is not an earlier body or point" % n)
        if field == "R":
            if b.get("R") is None:
                raise ModelError("'%s' has no R" % n)
            return Rot(b["R"], b["Rf"])
        pos = self.position(b)
        if field == "pos":
            return Vec(pos)
        if field in ("x", "y", "z"):
            return pos["xyz".index(field)]
        if field == "phi" and b.get("phi") is not None:
            return b["phi"]
        raise ModelError("'%s.%s' is not a member" % (n, field))

    def position(self, b):
        if b.get("pos") is not None:
            return b["pos"]
        return sp.Matrix([b.get(c, sp.Integer(0)) for c in "xyz"])

    def time_derivative(self, v):
        def d(e):
            return sum((sp.diff(e, q) * qd for q, qd in zip(self.q, self.qd)), sp.diff(e, T_SYM))
        if is_scalar(v):
            return d(v)
        if isinstance(v, Vec):
            return Vec(v.m.applyfunc(d))
        raise ModelError("dot() of a rotation")

    def parse(self, text, velocities=False):
        return Parser(self, text, velocities).list()

    def scalar(self, text, velocities=False):
        vals = self.parse(text, velocities)
        if len(vals) != 1 or not is_scalar(vals[0]):
            raise ModelError("a scalar expression is expected")
        return vals[0]

    def read(self):
        cur = None
        for lineno, raw in enumerate(open(self.path), 1):
            line = raw.split("#")[0].strip()
            if not line:
                continue
            try:
                self.cur = cur
                cur = self.statement(line, cur)
            except ModelError as e:
                raise ModelError("%s:%d: %s" % (self.path, lineno, e))
            except (sp.SympifyError, TypeError, ValueError) as e:
                raise ModelError("%s:%d: %s" % (self.path, lineno, e))
        self.finish()

    def statement(self, line, cur):
        mt = re.match(r"(R|pos|x|y|z|phi)\s*=(.*)$", line)
        if mt:
            if cur is None:
                raise ModelError("'%s =' outside a body or point" % mt.group(1))
            key, text = mt.group(1), mt.group(2)
            if key == "R":
                v = self.parse(text)
                if len(v) != 1 or not isinstance(v[0], Rot):
                    raise ModelError("R = needs a rotation")
                cur["R"], cur["Rf"] = v[0].m, v[0].f
                self.spatial = True
            elif key == "pos":
                v = self.parse(text)
                if len(v) != 1 or not isinstance(v[0], Vec):
                    raise ModelError("pos = needs a vector")
                cur["pos"] = v[0].m
                self.spatial = True
            else:
                cur[key] = self.scalar(text)
                if key == "z":
                    self.spatial = True
            return cur
        word, _, rest = line.partition(" ")
        rest = rest.strip()
        if word in ("coordinates", "parameters", "inputs"):
            rest = re.sub(r"\s*=\s*", "=", rest)
            for decl in re.split(r"[\s,]+", rest):
                if not decl:
                    continue
                name, _, dflt = decl.partition("=")
                s = sp.Symbol(name, real=True)
                self.env[name] = s
                {"coordinates": self.q, "parameters": self.p, "inputs": self.u}[word].append(s)
                self.defaults[name] = float(self.scalar(dflt)) if dflt else 0.0
                if word == "coordinates":
                    self.qd.append(sp.Symbol(name + "_dot", real=True))
        elif word == "model":
            self.name = rest
        elif word == "let":
            name, _, e = rest.partition("=")
            v = self.parse(e)
            if len(v) != 1:
                raise ModelError("let NAME = EXPR")
            self.env[name.strip()] = v[0]
        elif word in ("body", "point"):
            toks = rest.split(None, 1)
            cur = {"name": toks[0], "mass": sp.Integer(0), "I": None, "R": None, "kind": word}
            if word == "body":
                mt = re.match(r"mass\s+(.*?)(?:\s+inertia\s+(.*))?$", toks[1] if len(toks) > 1 else "")
                if not mt:
                    raise ModelError("body NAME mass EXPR [inertia ...]")
                cur["mass"] = self.scalar(mt.group(1))
                if mt.group(2):
                    cur["Iraw"] = self.parse(mt.group(2))
                self.bodies.append(cur)
            else:
                self.points[cur["name"]] = cur
            self.by_name[cur["name"]] = cur
            return cur
        elif word == "gravity":
            self.raw_gravity = self.parse(rest)
        elif word == "load":
            bname, _, e = rest.partition(" ")
            if bname not in self.by_name or self.by_name[bname]["kind"] != "body":
                raise ModelError("load on '%s', not an earlier body" % bname)
            self.raw_loads.append((self.by_name[bname], self.parse(e, velocities=True)))
        elif word == "force":
            c, _, e = rest.partition(" ")
            if c not in [s.name for s in self.q]:
                raise ModelError("force on '%s', not a coordinate" % c)
            self.force[c] = self.force.get(c, 0) + self.scalar(e, velocities=True)
        elif word == "potential":
            self.V += self.scalar(rest)
        elif word in ("constraint", "ground", "event", "impact", "set"):
            return None        # they do not enter M and F
        else:
            raise ModelError("statement '%s' is not read by this check" % word)
        return None if word != "body" else cur

    def finish(self):
        if not self.name:
            raise ModelError("%s: no model line" % self.path)
        for b in self.bodies:
            raw = b.pop("Iraw", None)
            if self.spatial:
                if raw is not None:
                    if len(raw) not in (3, 6) or not all(is_scalar(v) for v in raw):
                        raise ModelError("%s: body %s: inertia IXX, IYY, IZZ[, IXY, IYZ, IZX]"
                                         % (self.path, b["name"]))
                    ixx, iyy, izz = raw[:3]
                    ixy, iyz, izx = raw[3:] if len(raw) == 6 else (0, 0, 0)
                    b["I"] = sp.Matrix([[ixx, ixy, izx], [ixy, iyy, iyz], [izx, iyz, izz]])
                    if b["R"] is None:
                        raise ModelError("%s: body %s has an inertia and no R" % (self.path, b["name"]))
            else:
                if raw is not None:
                    if len(raw) != 1 or b.get("phi") is None:
                        raise ModelError("%s: planar body %s: inertia EXPR needs phi" % (self.path, b["name"]))
                    b["I"] = sp.diag(0, 0, raw[0])
                if b.get("phi") is not None:
                    r = rotz(b["phi"])
                    b["R"], b["Rf"] = r.m, r.f
            b["pos"] = self.position(b)
        n = 3 if self.spatial else 2
        g = self.raw_gravity or [0] * n
        if len(g) != n:
            raise ModelError("%s: gravity needs %d components" % (self.path, n))
        self.g = sp.Matrix(list(g) + [0] * (3 - n))
        self.loads = []
        for b, vals in self.raw_loads:
            if self.spatial and len(vals) in (3, 6):
                f, tq = vals[:3], (vals[3:] if len(vals) == 6 else [0, 0, 0])
            elif not self.spatial and len(vals) in (2, 3):
                f, tq = list(vals[:2]) + [0], [0, 0, vals[2] if len(vals) == 3 else 0]
            else:
                raise ModelError("%s: load on %s: wrong number of components" % (self.path, b["name"]))
            self.loads.append((b, sp.Matrix(f), sp.Matrix(tq)))

    def symbols(self):
        return self.q + self.qd + self.p + self.u + [T_SYM]


# ---- reference 1: KanesMethod, u_i = dq_i/dt ----
def kane(md):
    n = len(md.q)
    qf = [dynamicsymbols("kq_" + s.name, real=True) for s in md.q]
    uf = [dynamicsymbols("ku_" + s.name, real=True) for s in md.q]
    to_t = dict(zip(md.q, qf))
    to_t.update(dict(zip(md.qd, uf)))
    qdot_u = {f.diff(T_SYM): u for f, u in zip(qf, uf)}
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)

    def vec(col):
        return col[0] * N.x + col[1] * N.y + col[2] * N.z

    def at_t(e):
        return sp.sympify(e).xreplace(to_t)

    bodies, loads, frames, points = [], [], {}, {}
    for b in md.bodies:
        P = O.locatenew("P_" + b["name"], vec(b["pos"].applyfunc(at_t)))
        P.set_vel(N, P.pos_from(O).dt(N).xreplace(qdot_u))
        points[b["name"]] = P
        if b["R"] is not None:
            # a chain of frames, one per factor of R, each turned about its parent's axis
            B = N
            for k, (ax, ang) in enumerate(b["Rf"]):
                G = ReferenceFrame("B_%s_%d" % (b["name"], k))
                G.orient_axis(B, at_t(ang), ax[0] * B.x + ax[1] * B.y + ax[2] * B.z)
                B = G
            if B is N:
                B = ReferenceFrame("B_" + b["name"])
                B.orient_explicit(N, sp.eye(3))
            B.set_ang_vel(N, B.ang_vel_in(N).xreplace(qdot_u))
            frames[b["name"]] = B
        if b["I"] is not None:
            I = b["I"].applyfunc(at_t)
            dy = inertia(B, I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[1, 2], I[2, 0])
            bodies.append(RigidBody(b["name"], P, B, at_t(b["mass"]), (dy, P)))
        elif b["mass"] != 0:
            bodies.append(Particle(b["name"], P, at_t(b["mass"])))
        if b["mass"] != 0 and any(c != 0 for c in md.g):
            loads.append((P, vec(md.g.applyfunc(at_t)) * at_t(b["mass"])))
    for b, f, tq in md.loads:
        loads.append((points[b["name"]], vec(f.applyfunc(at_t))))
        if any(c != 0 for c in tq) and b["name"] in frames:
            loads.append((frames[b["name"]], vec(tq.applyfunc(at_t))))
    # generalized forces and the potential: torques on auxiliary frames spinning at u_i about N.z
    for i, s in enumerate(md.q):
        Q = md.force.get(s.name, 0) - sp.diff(md.V, s)
        if Q != 0:
            A = ReferenceFrame("A_" + s.name)
            A.set_ang_vel(N, uf[i] * N.z)
            loads.append((A, at_t(Q) * N.z))
    km = KanesMethod(N, q_ind=qf, u_ind=uf, kd_eqs=[f.diff(T_SYM) - u for f, u in zip(qf, uf)])
    km.kanes_equations(bodies, loads)
    back = {v: k for k, v in to_t.items()}
    M = km.mass_matrix.xreplace(back)
    F = km.forcing.xreplace(back)
    left = (M.free_symbols | F.free_symbols) - set(md.symbols())
    if left or M.atoms(sp.Derivative) or F.atoms(sp.Derivative):
        raise ModelError("KanesMethod left unknown symbols %s" % left)
    return M.reshape(n, n), F.reshape(n, 1)


# ---- reference 2: Lagrange's equations from T = 1/2 m v.v + 1/2 w.I.w, [w]x = R^T dR/dt ----
# d/dt(dT/dqd_i) - dT/dq_i = Q_i - dV/dq_i, with T's derivatives taken through v and w by the
# chain rule (T is a quadratic form in qd: dT/dqd_i = m v.Jv_i + w.I.Jw_i, Jv = dv/dqd,
# Jw = dw/dqd), instead of differentiating one large scalar T: so M = d2T/dqd2 = sum m Jv'Jv +
# Jw' I Jw and F_i = Q_i - dV/dq_i + dT/dq_i - [d/dt(dT/dqd_i)] at qdd = 0.  w is in body axes.
def lagrange(md):
    n = len(md.q)
    qdv = sp.Matrix(md.qd)
    V = md.V
    Q = [md.force.get(s.name, sp.Integer(0)) for s in md.q]
    M = sp.zeros(n, n)
    F = sp.zeros(n, 1)
    omega_world = {}

    def ddt(e):          # d/dt at qdd = 0 of an expression of q and qd
        return (e.jacobian(md.q) * qdv)
    for b in md.bodies:
        m = b["mass"]
        Jv = b["pos"].jacobian(md.q)       # = dv/dqd, with v = Jv qd
        v = Jv * qdv
        a0 = ddt(v)
        V -= m * (md.g.T * b["pos"])[0, 0]
        if m != 0:
            M += m * Jv.T * Jv
            for i in range(n):
                # m d/dt(v.Jv_i) - m v.dv/dq_i = m a0.Jv_i, since d/dt Jv_i = dv/dq_i
                F[i] -= m * (a0.T * Jv[:, i])[0, 0]
        if b["R"] is not None:
            # [w]x = R^T dR/dt by the product rule: for R = A B, w = B^T w(A) + w(B), each
            # factor's own w from its R_k^T dR_k/dt
            w = sp.zeros(3, 1)
            for ax, ang in b["Rf"]:
                Rk = rot_axis(ax[0], ax[1], ax[2], ang).m
                Rkd = sum((sp.diff(Rk, q) * qd for q, qd in zip(md.q, md.qd)), sp.zeros(3, 3))
                S = (Rk.T * Rkd).applyfunc(lambda e: sp.trigsimp(sp.expand(e)))
                w = Rk.T * w + sp.Matrix([S[2, 1], S[0, 2], S[1, 0]])
            omega_world[b["name"]] = b["R"] * w
            if b["I"] is not None:
                I = b["I"]
                Jw = w.jacobian(md.qd)
                M += Jw.T * I * Jw
                Iw = I * w
                wd0 = ddt(w)
                for i in range(n):
                    dTdq = (Iw.T * sp.diff(w, md.q[i]))[0, 0]
                    dtp = (wd0.T * I * Jw[:, i])[0, 0] + (Iw.T * ddt(Jw[:, i]))[0, 0]
                    F[i] += dTdq - dtp
    for b, f, tq in md.loads:
        J = b["pos"].jacobian(md.q)
        for i in range(n):
            Q[i] += (f.T * J[:, i])[0, 0]
            if b["name"] in omega_world and any(c != 0 for c in tq):
                Q[i] += (tq.T * sp.diff(omega_world[b["name"]], md.qd[i]))[0, 0]
    for i in range(n):
        F[i] += Q[i] - sp.diff(V, md.q[i])
    return M, F


def self_test():
    """The frame convention, numerically: rotz(a) spins at a_dot about the world's z, and the
    columns of R = rotz(a)*rotx(b) are the body axes in world components."""
    a, b = dynamicsymbols("st_a st_b")
    N, B = ReferenceFrame("N"), ReferenceFrame("B")
    R = (rotz(a).m * rotx(b).m)
    B.orient_explicit(N, R)
    vals = {a: 0.7, b: -0.4, a.diff(T_SYM): 1.3, b.diff(T_SYM): 0.6}
    for k, ax in enumerate((B.x, B.y, B.z)):
        col = ax.express(N).to_matrix(N) - R[:, k]
        assert all(abs(float(c.subs(vals))) < 1e-14 for c in col), "orient_explicit convention"
    C = ReferenceFrame("C")
    C.orient_explicit(N, rotz(a).m)
    w = C.ang_vel_in(N).express(N).to_matrix(N)
    assert [float(c.subs(vals)) for c in w] == [0.0, 0.0, 1.3], "rotz angular velocity"


# ---- numbers ----
def functions(M, F, syms):
    return (sp.lambdify(syms, M.tolist(), "math", cse=True),
            sp.lambdify(syms, [F[i, 0] for i in range(F.rows)], "math", cse=True))


def states(md):
    rng = random.Random(21)
    out = []
    for _ in range(STATES):
        s = {}
        for q, qd in zip(md.q, md.qd):
            s[q] = rng.uniform(-1.5, 1.5)
            s[qd] = rng.uniform(-2, 2)
        for p in md.p:
            s[p] = rng.uniform(0.5, 2)
        for u in md.u:
            s[u] = rng.uniform(-1, 1)
        s[T_SYM] = rng.uniform(0, 5)
        out.append(s)
    return out


def error(Ma, Fa, Mb, Fb):
    n = len(Fa)
    sm = max(max(abs(float(Ma[i][j])) for i in range(n) for j in range(n)), 1e-300)
    sf = max(max(abs(float(v)) for v in Fa), 1e-300)
    em = max(abs(float(Mb[i][j]) - float(Ma[i][j])) for i in range(n) for j in range(n)) / sm
    ef = max(abs(float(Fb[i]) - float(Fa[i])) for i in range(n)) / sf
    if em != em or ef != ef:
        return float("inf")
    return max(em, ef)


def header_defines(path, name):
    text = open(path).read()
    prefix = name.upper() + "_"

    def names(key):
        mt = re.search(r"#define %s%s \{(.*)\}" % (prefix, key), text)
        if not mt:
            raise ModelError("%s: no %s%s" % (path, prefix, key))
        return re.findall(r'"([^"]*)"', mt.group(1))
    mt = re.search(r"#define %sFORCES_TAKE_T (\d)" % prefix, text)
    mr = re.search(r"#define %sREAL (\w+)" % prefix, text)
    if mr and mr.group(1) != "double":
        raise ModelError("%s: the real type is %s, not double" % (path, mr.group(1)))
    return names("Q_NAMES"), names("P_NAMES"), names("U_NAMES"), bool(mt and mt.group(1) == "1")


def compare_generated(gen, md, Mf, Ff, sts, tmp):
    """The worst error of each method's mass and forces against the reference."""
    name = md.name
    srcs = [os.path.join(gen, "%s_%s.c" % (name, k)) for k in ("lagrange", "tmt")]
    for s in srcs:
        if not os.path.exists(s):
            raise ModelError("no generated file %s" % s)
    so = os.path.join(tmp, name + ".so")
    subprocess.check_call(["cc", "-shared", "-fPIC", "-O1", "-o", so] + srcs + ["-lm"])
    lib = ctypes.CDLL(so)
    worst = {}
    for method in ("lagrange", "tmt"):
        qn, pn, un, take_t = header_defines(os.path.join(gen, "%s_%s.h" % (name, method)), name)
        if qn != [s.name for s in md.q]:
            raise ModelError("%s: the header's coordinates %s differ from the model's" % (method, qn))
        known = {s.name: s for s in md.p + md.u}
        for nm in pn + un:
            if nm not in known:
                raise ModelError("%s: the header's %s is not a parameter or input" % (method, nm))
        dbl = ctypes.POINTER(ctypes.c_double)
        mass = getattr(lib, "%s_%s_mass" % (name, method))
        forces = getattr(lib, "%s_%s_forces" % (name, method))
        mass.restype = forces.restype = None
        mass.argtypes = [dbl, dbl, dbl]
        forces.argtypes = ([ctypes.c_double] if take_t else []) + [dbl] * 5
        n = len(md.q)
        w = 0.0
        for s in sts:
            s = dict(s)
            for sym in md.p + md.u:
                if sym.name not in pn + un:       # a baked parameter: its default is in the code
                    s[sym] = md.defaults[sym.name]
            args = [s[x] for x in md.symbols()]
            Mref, Fref = Mf(*args), Ff(*args)

            def arr(vals, size=0):
                return (ctypes.c_double * max(1, size, len(vals)))(*vals)
            q = arr([s[x] for x in md.q])
            qd = arr([s[x] for x in md.qd])
            p = arr([s[known[x]] for x in pn])
            u = arr([s[known[x]] for x in un] + [s[T_SYM]])
            Mc, Fc = arr([], n * n), arr([], n)
            mass(q, p, Mc)
            if take_t:
                forces(s[T_SYM], q, qd, p, u, Fc)
            else:
                forces(q, qd, p, u, Fc)
            w = max(w, error(Mref, Fref, [[Mc[i * n + j] for j in range(n)] for i in range(n)],
                             [Fc[i] for i in range(n)]))
        worst[method] = w
    return worst


def main(argv):
    if len(argv) < 3:
        sys.stderr.write("usage: sympy_spatial.py GENERATED_DIR|- MODEL...\n")
        return 2
    gen = None if argv[1] == "-" else argv[1]
    self_test()
    failed = 0

    def report(case, good, detail):
        nonlocal failed
        print("%s %s" % ("ok" if good else "not ok", case))
        sys.stdout.flush()
        if detail:
            sys.stderr.write("  %s: %s\n" % (case, detail))
        failed += 0 if good else 1

    with tempfile.TemporaryDirectory() as tmp:
        for path in argv[2:]:
            base = os.path.splitext(os.path.basename(path))[0]
            try:
                md = Model(path)
                base = md.name
                syms = md.symbols()
                Mk, Fk = kane(md)
                Ml, Fl = lagrange(md)
                kf, lf = functions(Mk, Fk, syms), functions(Ml, Fl, syms)
                sts = states(md)
                w = 0.0
                for s in sts:
                    args = [s[x] for x in syms]
                    w = max(w, error(kf[0](*args), kf[1](*args), lf[0](*args), lf[1](*args)))
            except (ModelError, OSError) as e:
                report(base + "-reference", False, str(e))
                continue
            good = w <= TOL
            report(base + "-reference", good,
                   "KanesMethod vs Lagrange, %d states, largest relative error %.2g" % (STATES, w))
            if gen is None:
                continue
            if not good:
                for method in ("lagrange", "tmt"):
                    report("%s-%s" % (base, method), False, "not compared: the references disagree")
                continue
            try:
                worst = compare_generated(gen, md, kf[0], kf[1], sts, tmp)
            except (ModelError, OSError, AttributeError, subprocess.CalledProcessError) as e:
                for method in ("lagrange", "tmt"):
                    report("%s-%s" % (base, method), False, str(e))
                continue
            for method in ("lagrange", "tmt"):
                report("%s-%s" % (base, method), worst[method] <= TOL,
                       "generated %s vs KanesMethod, %d states, largest relative error %.2g"
                       % (method, STATES, worst[method]))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
