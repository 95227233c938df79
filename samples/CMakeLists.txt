# Sample applications (march, nurbs, tex3d) arrive with the measurements work.
