// A sphere of radius 25 mm.
translate([10, 20, 30]) sphere(r = 25, $fn = 32);
