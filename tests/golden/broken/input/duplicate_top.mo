model Twice
  Real y = 2;
end Twice;
