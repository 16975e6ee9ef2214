// Two books 120 x 30 x 200 mm standing 80 mm apart, covers facing each other.
translate([0, 40, 0]) cube([120, 30, 200]);
translate([0, -70, 0]) cube([120, 30, 200]);
