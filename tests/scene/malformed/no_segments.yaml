name: malformed
line:
  segments: []
