// vmtc: --dump=cpp -m ExternalObjectStringArgument
// A String argument of a constructor is fixed when the model is compiled: a literal, or a String
// parameter bound to one; a concatenation is not supported.
model ExternalObjectStringArgument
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
  parameter String directory = "data/";
  parameter Table t = Table(directory + "table.txt", 1);
  Real y = lookup(t, time);
end ExternalObjectStringArgument;

// Result:
// codegen/external_object_string_argument.mo:25:29: error[U001]: not supported: the String argument 'directory + "table.txt"' of an external object constructor (only a String literal, or a String parameter bound to one)
//  25 |   parameter Table t = Table(directory + "table.txt", 1);
//     |                             ^~~~~~~~~~~~~~~~~~~~~~~
// help: structural analysis is a narrower subset for now; see docs/architecture.md
// 1 error found
// exit: 1
// endResult
