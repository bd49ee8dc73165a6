name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
---
name: malformed
line:
  segments:
    - {type: synthetic, length_m: 80}
