# make install with a DESTDIR and a relative PREFIX is refused (DESTDIR=D PREFIX=rel wrote into Drel, beside D), and a DESTDIR holding '$(shell ...)' is refused before its command runs (make expanded the recipe, and ran the command, before the refusal)
# run: V=$(realpath $W); make -s install B=$B DESTDIR="$V/d" PREFIX=rel 2>$W/rel.err; echo "relative: $?"; make -s install B=$B DESTDIR="$V/s\$(shell touch $V/ran)" PREFIX=/usr 2>$W/shell.err; echo "shell: $?"
# stdout: relative: 2
# stdout: shell: 2
# then: [ ! -e $W/ran ] && [ -z "$(find $W -mindepth 1 -type d)" ]
# then: grep -q "PREFIX must be an absolute path when DESTDIR is set (it is 'rel')" $W/rel.err && grep -q 'may not contain a quote or backslash or dollar' $W/shell.err
