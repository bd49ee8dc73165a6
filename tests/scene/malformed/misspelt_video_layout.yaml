name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
video:
  layout: raport
