// A flat ring: outer radius 30 mm, inner radius 20 mm, 8 mm thick.
difference() {
  cylinder(r = 30, h = 8, $fn = 64);
  translate([0, 0, -1]) cylinder(r = 20, h = 10, $fn = 64);
}
