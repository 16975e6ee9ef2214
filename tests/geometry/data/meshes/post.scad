// A round post: radius 10 mm, 120 mm tall.
cylinder(r = 10, h = 120, $fn = 48);
