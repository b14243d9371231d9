model 'quoted name'
  Real 'a b'(start = 1) "string with \"escapes\" \\ \n\t and
multiple lines";
  String s = "a" + "b";
  /* block
     comment */ Real y; // line comment
equation
  'a b' = -y^2;
end 'quoted name';
