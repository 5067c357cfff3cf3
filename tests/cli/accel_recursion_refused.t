# --accel recursion on a model that is not a tree of rigidly carried bodies (the compass gait's hip is a point mass on the stance leg, with no frame to carry the swing leg by; the 3-D biped's likewise) is refused with the reason, exit status 2, and writes nothing; --accel takes only auto, solve or recursion
# setup: mkdir -p $W/out
# run: $EOMGEN --accel recursion tests/models/compass.model -o $W/out
# status: 2
# stderr: eomgen: --accel recursion: model 'compass' is not a tree of bodies, each carried rigidly by its parent
# then: [ -z "$(ls $W/out)" ]
# then: $EOMGEN --accel recursion models/biped3d.model -o $W/out 2>$W/e3; [ $? = 2 ] && grep -q "model 'biped3d' is not a tree of bodies" $W/e3 && [ -z "$(ls $W/out)" ]
# then: $EOMGEN --accel fast models/pendulum.model -o $W/out 2>$W/e4; [ $? = 2 ] && grep -q "^eomgen: --accel takes auto, solve or recursion, not 'fast'" $W/e4
