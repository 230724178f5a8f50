format: jb-book
root: book/intro
parts:
  - caption: Reading this companion
    chapters:
      - file: book/conventions
  - caption: Approximating curvature (§5.7)
    chapters:
      - file: book/gaussian-curvature
      - file: book/mean-curvature
  - caption: Reference
    chapters:
      - file: book/api
