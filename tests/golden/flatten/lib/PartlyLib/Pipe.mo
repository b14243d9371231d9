within PartlyLib;
model Pipe
  Fluid a;
end Pipe;
