// A 120 x 80 x 6 mm plate with three round holes of radii 5, 8 and 12 mm.
difference() {
  cube([120, 80, 6]);
  translate([20, 20, -1]) cylinder(r = 5, h = 8, $fn = 40);
  translate([60, 50, -1]) cylinder(r = 8, h = 8, $fn = 48);
  translate([95, 30, -1]) cylinder(r = 12, h = 8, $fn = 64);
}
