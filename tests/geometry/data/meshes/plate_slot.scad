// A 100 x 60 x 6 mm plate with a slot 10 mm wide and 30 mm deep, open at the edge y = 0.
difference() {
  cube([100, 60, 6]);
  translate([45, -1, -1]) cube([10, 31, 8]);
}
