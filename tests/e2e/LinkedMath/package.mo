within;
package LinkedMath "External C code kept in the package's Resources (MLS 12.9.4, 13.5)"
  function cubeRoot "from Resources/Library/linux64, the default LibraryDirectory"
    input Real x;
    output Real y;
  external "C" y = linked_math_cube_root(x) annotation(Library = "linkedmath");
  end cubeRoot;

  function doubled "from a LibraryDirectory given as a modelica:// URI"
    input Real x;
    output Real y;
  external "C" y = linked_math_doubled(x) annotation(Library = "linkedmathextra", LibraryDirectory = "modelica://LinkedMath/Resources/Extra");
  end doubled;

  package Inner "stored in LinkedMath's file: modelica://LinkedMath.Inner/ is LinkedMath's directory"
    function tripled
      input Real x;
      output Real y;
    external "C" y = linked_math_tripled(x) annotation(Library = "linkedmathextra", LibraryDirectory = "modelica://LinkedMath.Inner/Resources/Extra");
    end tripled;
  end Inner;

  model Use
    Real x(start = 1, fixed = true);
    Real y, z;
  equation
    der(x) = -doubled(x);
    y = cubeRoot(time + 1);
    z = Inner.tripled(time);
    annotation(experiment(StopTime = 1, Interval = 0.1, Tolerance = 1e-9));
  end Use;
end LinkedMath;
