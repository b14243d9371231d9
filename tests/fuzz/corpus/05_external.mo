function cfun
  input Real u;
  output Real y;
external "C" y = c_fun(u, 2) annotation(Library = "m", Include = "#include \"m.h\"");
annotation(derivative = cfun_der);
end cfun;
