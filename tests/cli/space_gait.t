# --gait on a 3-D walker: the rimless wheel of space_release.t, rolling in a plane turned by psi about z on a slope tilted in x and y, has the planar wheel's gait, theta_dot = cot(2 alpha0) sqrt(4 (g/l) sin(alpha0) sin(gamma)) = 1.2243971 after the impact, the map's eigenvalue cos(2 alpha0)^2 = 1/2, and a step as long as the chord 2 l sin(alpha0) = 0.76536686, its z part included
# setup: sed -n '/^#!model/,$p' $CASE | sed 1d >$W/wheel3.model
# run: XDG_CACHE_HOME=$(realpath $W)/cache $EOMSIM $W/wheel3.model --gait --json $W/g.json
# stdout: step length  0.76536686
# stdout: theta'        1.2243971
# stdout:    0.4999999
# stdout: stable: yes
#!model
model wheel3
coordinates theta=0
parameters m=1 l=1 g=9.81 gamma=0.1 alpha0=pi/8 psi=0.7
body hub mass m
  pos = (l*sin(theta + gamma)*cos(psi), l*sin(theta + gamma)*sin(psi), l*cos(theta + gamma))
point foot
  pos = hub.pos + l*(sin(2*alpha0 - theta - gamma)*cos(psi), sin(2*alpha0 - theta - gamma)*sin(psi), -cos(2*alpha0 - theta - gamma))
gravity 0, 0, -g
ground sin(gamma)*cos(psi), sin(gamma)*sin(psi), cos(gamma)
event step when cos(theta) - cos(2*alpha0 - theta) falling
  impact foot release
  set theta = theta - 2*alpha0
