model U
  replaceable model K = L constrainedby L;
  redeclare Real x;
  stream Real h;
  M m(redeclare model K = N);
equation
  for i loop x[i] = 0; end for;
end U;
expandable connector Bus
end Bus;
operator record Complex
end Complex;
model extends Base(x = 1)
end Base;
type D = der(f, x);
type E = enumeration(:);
