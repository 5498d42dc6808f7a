# The `blast` command: a thin front over the libraries.
