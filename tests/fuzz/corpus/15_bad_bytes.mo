model Bad
  Real x = 2 ? 3;
  Real y = ÿ;
end Bad;
