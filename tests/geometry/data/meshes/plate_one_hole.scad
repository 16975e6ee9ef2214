// A 100 x 60 x 5 mm plate with one round hole of radius 10 mm.
difference() {
  cube([100, 60, 5]);
  translate([50, 30, -1]) cylinder(r = 10, h = 7, $fn = 48);
}
