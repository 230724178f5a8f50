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
  - caption: Beyond surfaces (§5.8)
    chapters:
      - file: book/generalizations
  - caption: curvlib in practice
    chapters:
      - file: book/real-meshes
      - file: book/reliability
      - file: book/api
