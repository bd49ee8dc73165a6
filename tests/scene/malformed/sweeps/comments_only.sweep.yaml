# nothing here yet
# name: malformed
