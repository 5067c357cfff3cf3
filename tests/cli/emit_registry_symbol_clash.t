# Two valid models whose generated names coincide: model a's event b_lagrange_mass makes a_lagrange_event_b_lagrange_mass, the mass matrix function of model a_lagrange_event_b. The registry is refused, naming both models and the name, and nothing is written; each model alone generates.
# setup: printf 'model a\ncoordinates th=0.1\nparameters g=9.81\nbody b mass 1\n  x = sin(th)\n  y = -cos(th)\ngravity 0, -g\nevent b_lagrange_mass when th falling\n  set th = -th\n' >$W/a.model && printf 'model a_lagrange_event_b\ncoordinates th=0.1\nparameters g=9.81\nbody b mass 1\n  x = sin(th)\n  y = -cos(th)\ngravity 0, -g\n' >$W/a_lagrange_event_b.model && mkdir $W/out
# run: $EOMGEN --registry -o $W/out $W/a.model $W/a_lagrange_event_b.model
# status: 1
# stderr: eomgen: error: models 'a' (
# stderr: would both define 'a_lagrange_event_b_lagrange_mass' in the registry's files
# then: [ -z "$(ls $W/out)" ]
# then: $EOMGEN -o $W/out $W/a.model && $EOMGEN -o $W/out $W/a_lagrange_event_b.model
