# eomsim in an install of its own whose template is a FIFO: the cache key's hash of the templates does not wait on it, and the generator refuses it by path and reason (exit 1, not a wait for a writer that never comes)
# setup: mkdir -p $W/inst/bin $W/inst/share/eomgen/templates $W/inst/include && cp $EOMSIM $W/inst/bin/ && cp templates/*.in $W/inst/share/eomgen/templates/ && cp runtime/eom.h $W/inst/include/
# setup: rm $W/inst/share/eomgen/templates/method.c.in && mkfifo $W/inst/share/eomgen/templates/method.c.in
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; timeout 20 $W/inst/bin/eomsim models/pendulum.model --t-end 0.1 --quiet
# status: 1
# stderr: cannot read template
# stderr: method.c.in': it is not a regular file (a FIFO, device or socket)
