# The cache key covers every template the model's files are made from: in an install of its own (bin/eomsim beside share/eomgen/templates and include/eom.h, as home.c finds them), a model with an event is compiled once for two runs, and again after each template in turn is edited (a comment added), the four event templates (method_event*.in) among them
# setup: mkdir -p $W/inst/bin $W/inst/share/eomgen/templates $W/inst/include && cp $EOMSIM $W/inst/bin/ && cp templates/*.in $W/inst/share/eomgen/templates/ && cp runtime/eom.h $W/inst/include/
# setup: sed -n '/^model ball/,$p' $CASE >$W/ball.model
# setup: printf '#!/bin/sh\ncase " $* " in *" -shared "*) echo x >>%s/count ;; esac\nexec cc "$@"\n' $W >$W/cc.sh && chmod +x $W/cc.sh
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; s="$W/inst/bin/eomsim $W/ball.model --cc $W/cc.sh --t-end 0.1 --quiet"; $s && $s && echo "twice: $(wc -l <$W/count)" && n=0 && for t in templates/*.in; do printf '/* edited */\n' >>$W/inst/share/eomgen/templates/${t#templates/} && $s || exit 1; n=$((n + 1)); done && echo "edited $n: $(wc -l <$W/count)" && ls templates/method_event*.in | wc -l
# stdout: twice: 1
# no-stderr: error
# then: n=$(ls templates/*.in | wc -l) && grep -qx "edited $n: $((n + 1))" $W/stdout && [ "$(tail -n 1 $W/stdout)" = 4 ]
# then: grep -rq 'edited' $W/cache/eomgen/*/ball_lagrange.c
model ball
coordinates py=1
parameters m=1 g=9.81 e=0.5
body b mass m
  x = 0
  y = py
gravity 0, -g
event bounce when py falling
  impact b normal 0, 1 restitution e
