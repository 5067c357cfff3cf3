# eomgen --print latex shows the seed's mass matrix in its own notation, up to the order of
# terms and factors. The seed prints (its equation for M):
#   I + M * l^2 + (5 * l^2 * m)/4   &   (l^2 * m * \cos(\alpha + \beta))/2
#   (l^2 * m * \cos(\alpha + \beta))/2   &   (m * l^2)/4 + I
# transcribed here term by term into LaTeX with factors in the model's parameter order.
# run: $EOMGEN --print latex $CASE >$W/out.tex
# then: sed -n '/^.mathbf{M} = /,/end{bmatrix}/p' $W/out.tex | sed -n 2p | sed 's/ \\\\$//' >$W/row1
# then: sed -n '/^.mathbf{M} = /,/end{bmatrix}/p' $W/out.tex | sed -n 3p >$W/row2
# then: cut -d'&' -f1 $W/row1 | sed 's/ *$//' | sed 's/ + /\n/g' | sort >$W/m11 && printf '%s\n' 'I' 'l^{2} M' '\frac{5 l^{2} m}{4}' | sort | cmp - $W/m11
# then: cut -d'&' -f2 $W/row1 | sed 's/^ *//' | grep -qxF '\frac{l^{2} m \cos\left(\alpha + \beta\right)}{2}'
# then: cut -d'&' -f1 $W/row2 | sed 's/ *$//' | grep -qxF '\frac{l^{2} m \cos\left(\alpha + \beta\right)}{2}'
# then: cut -d'&' -f2 $W/row2 | sed 's/^ *//' | sed 's/ + /\n/g' | sort >$W/m22 && printf '%s\n' 'I' '\frac{l^{2} m}{4}' | sort | cmp - $W/m22
# then: grep -q 'begin{bmatrix}' $W/out.tex && grep -q '\\dot{\\beta}^{2}' $W/out.tex
model seed_print
coordinates alpha beta
parameters  l=1 m=5 M=10 I=0.4 g=9.81 gamma=0.05
inputs      Qa Qb
body stance mass m inertia I
  x   = l/2*sin(alpha + gamma)
  y   = l/2*cos(alpha + gamma)
  phi = alpha + gamma
body hip mass M
  x = l*sin(alpha + gamma)
  y = l*cos(alpha + gamma)
body swing mass m inertia I
  x   = hip.x + l/2*sin(beta - gamma)
  y   = hip.y - l/2*cos(beta - gamma)
  phi = beta - gamma
gravity 0, g
force alpha Qa
force beta  Qb
