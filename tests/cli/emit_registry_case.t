# Models whose names differ only in case share macros and include guards: refused, nothing written
# run: E=$(cd "$(dirname $EOMGEN)" && pwd)/eomgen && mkdir -p $W/m && cp models/pendulum.model $W/m/ && sed 's/^model pendulum/model Pendulum/' models/pendulum.model >$W/m/Pendulum.model && cd $W && $E --registry -o . m/pendulum.model m/Pendulum.model
# status: 1
# stderr-first: eomgen: error: models 'pendulum' ('m/pendulum.model') and 'Pendulum' ('m/Pendulum.model') differ only in case: their macros and include guards would clash
# then: [ ! -e $W/eom_models.c ]
