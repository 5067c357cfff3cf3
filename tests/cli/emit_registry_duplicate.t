# A model given twice to --registry would define its tables twice: refused, nothing written
# run: $EOMGEN --registry -o $W models/pendulum.model models/biped.model models/pendulum.model
# status: 1
# stderr-first: eomgen: error: model 'pendulum' is in the registry twice: 'models/pendulum.model' and 'models/pendulum.model'
# then: [ ! -e $W/eom_models.c ]
