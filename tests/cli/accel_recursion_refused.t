# --accel recursion on a model that is not a tree with one coordinate or none per joint (the spring pendulum's bob moves with its length and its angle at once) is refused with the reason, exit status 2, and writes nothing; on a 3-D model likewise; --accel takes only auto, solve or recursion
# setup: mkdir -p $W/out
# run: $EOMGEN --accel recursion tests/models/stiff_spring.model -o $W/out
# status: 2
# stderr: eomgen: --accel recursion: model 'stiff_spring' is not a tree of bodies with one coordinate or none per joint
# then: [ -z "$(ls $W/out)" ]
# then: $EOMGEN --accel recursion models/biped3d.model -o $W/out 2>$W/e3; [ $? = 2 ] && grep -q "is 3-D (the recursion is for planar models)" $W/e3 && [ -z "$(ls $W/out)" ]
# then: $EOMGEN --accel fast models/pendulum.model -o $W/out 2>$W/e4; [ $? = 2 ] && grep -q "^eomgen: --accel takes auto, solve or recursion, not 'fast'" $W/e4
