# Broken on purpose: the list of link lengths is never closed.
format: rrsim-scene/1
name: syntax_error
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05
  radius: 0.02
