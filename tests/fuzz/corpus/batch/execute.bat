execute("echo 1", v)
