# Broken on purpose: a list, not a mapping
- format
- robot
