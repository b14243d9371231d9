within VMT;
package Examples "Small complete models that show the use of the library"
  annotation(Documentation(info = "<html><p>Each example is a balanced model with an <code>experiment</code> annotation; the golden tests in <code>tests/golden/library</code> check and flatten them.</p></html>"));
end Examples;
