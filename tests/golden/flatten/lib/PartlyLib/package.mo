package PartlyLib
  "A library with constructs outside the vmtc subset in classes that not every model uses"
  model Inline
    "Defined in package.mo; uses a replaceable component, outside the subset"
    replaceable Real r = 1;
  end Inline;
end PartlyLib;
