within VMT;
package Constants "Mathematical constants used in VMT"
  final constant Real pi = 3.14159265358979323846 "ratio of a circle's circumference to its diameter";
  annotation(Documentation(info = "<html><p>Constants needed by VMT models (the library does not depend on the Modelica Standard Library).</p></html>"));
end Constants;
