name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
wavs: {height_m: 1}
