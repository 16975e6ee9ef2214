// A 40 x 40 x 30 mm block with a through-hole of radius 8 mm along x (a thick hole).
difference() {
  cube([40, 40, 30]);
  translate([-1, 20, 15]) rotate([0, 90, 0]) cylinder(r = 8, h = 42, $fn = 48);
}
