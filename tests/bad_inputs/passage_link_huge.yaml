# Broken on purpose: a passage link index beyond any integer
format: rrsim-scene/1
name: passage_link_huge
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: w, type: hole, center: [0.25, 0, 0.3], normal: [1, 0, 0], up: [0, 0, 1], thickness: 0.02, size: [1, 1], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
passages:
  - {obstacle: w, link: 99999999999999999999999}
