# An output "folder" that is a file is refused with the reason, before any work
# run: echo x >$W/file && $EOMGEN models/pendulum.model -o $W/file
# status: 1
# stderr: as the output folder: Not a directory
# then: [ "$(cat $W/file)" = x ]
