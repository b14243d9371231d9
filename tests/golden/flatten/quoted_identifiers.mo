// vmtc: flatten -m 'quoted-model'
// Quoted identifiers (also as the model name), concatenated description strings, matrix
// construction from vectors ([v, v] is 2x2, [v; v] is 4x1, MLS 10.4.2), a nested if-expression
// (printed with parentheses) and a graphical annotation (dropped).
model 'quoted-model' "description with ü"
  Real 'x.y' = 1 "a" + "b";
  Real v[2] = {1, 2};
  Real w[4] = cat(1, v, v);
  Real M[2, 2] = [v, v];
  Real N[4, 1] = [v; v];
  Real s = if 'x.y' > 0 then 1 else if 'x.y' < -1 then 2 else 3;
  annotation(Icon(graphics = {Line(points = {{0, 0}, {1, 1}})}));
end 'quoted-model';

// Result:
// class 'quoted-model' "description with ü"
//   Real 'x.y' = 1 "ab";
//   Real v[2] = {1, 2};
//   Real w[4] = cat(1, v, v);
//   Real M[2, 2] = [v, v];
//   Real N[4, 1] = [v; v];
//   Real s = if 'x.y' > 0 then 1 else (if 'x.y' < -1 then 2 else 3);
// end 'quoted-model';
// exit: 0
// endResult
