format: jb-book
root: book/intro
parts:
  - caption: Reading this companion
    chapters:
      - file: book/conventions
      - file: book/errata
  - caption: Smooth surfaces (§5.1–§5.5)
    chapters:
      - file: book/thinking-about-curvature
      - file: book/differential
      - file: book/second-fundamental-form
      - file: book/principal-curvatures
      - file: book/gaussian-and-mean-curvature
      - file: book/mean-curvature-normal
  - caption: Why curvature matters (§5.6)
    chapters:
      - file: book/applications
  - caption: Approximating curvature (§5.7)
    chapters:
      - file: book/tensor-methods
      - file: book/gaussian-curvature
      - file: book/mean-curvature
      - file: book/comparison
  - caption: Beyond surfaces (§5.8)
    chapters:
      - file: book/generalizations
  - caption: Exercises (§5.9)
    chapters:
      - file: book/exercises
      - file: book/instructors
  - caption: curvlib in practice
    chapters:
      - file: book/real-meshes
      - file: book/reliability
      - file: book/api
      - file: book/references
