format: jb-book
root: intro
chapters:
  - file: fluid
  - file: ibm
  - file: particles
  - file: coupled
  - file: backends
  - file: stability
  - file: results
