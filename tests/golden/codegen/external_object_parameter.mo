// vmtc: --dump=cpp -m ExternalObjectParameter
// Parameters are computed before the external objects are constructed, so a parameter binding
// cannot call a function of an object (an equation can).
model ExternalObjectParameter
  class Table
    extends ExternalObject;
    function constructor
      input String fileName;
      input Real scale;
      output Table table;
    external "C" table = openTable(fileName, scale) annotation(Library = "table");
    end constructor;
    function destructor
      input Table table;
    external "C" closeTable(table) annotation(Library = "table");
    end destructor;
  end Table;
  function lookup
    input Table table;
    input Real u;
    output Real y;
  external "C" y = tableLookup(table, u) annotation(Library = "table");
  end lookup;
  parameter Table t = Table("data.txt", 1);
  parameter Real y0 = lookup(t, 0);
  Real y = y0 + time;
end ExternalObjectParameter;

// Result:
// codegen/external_object_parameter.mo:25:18: error[U002]: not supported by code generation yet: parameter 'y0' depends on the external object 't' (parameters are computed before the external objects are constructed)
//  25 |   parameter Real y0 = lookup(t, 0);
//     |                  ^~
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
