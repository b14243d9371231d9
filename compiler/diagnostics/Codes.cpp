#include "diagnostics/Codes.h"

#include <algorithm>

namespace vmt {
namespace {

constexpr DiagnosticCode kCodes[] = {
    // P: parse (parser)
    {"P001", "syntax error"},
    {"P002", "end name differs from the class name"},
    {"P003", "lexical error"},
    // L: load (load)
    {"L001", "a file cannot be read"},
    {"L002", "an imported library is not on the library path"},
    {"L003", "a library file does not define the expected class"},
    {"L004", "a within clause names a package that is not loaded"},
    // N: name lookup (instantiate)
    {"N001", "undefined name, class, function or element"},
    {"N002", "duplicate declaration"},
    {"N003", "unknown named argument or record field"},
    {"N004", "a non-constant of an enclosing class or package used"},
    {"N005", "a disabled conditional component used"},
    {"N006", "a protected element accessed with dot notation"},
    // M: modification (instantiate)
    {"M001", "modification of a non-existent element or attribute"},
    {"M002", "a final element modified"},
    {"M003", "an element modified twice in one modification"},
    {"M004", "an outer element modified"},
    {"M005", "a protected element modified from outside"},
    // I: instantiation (instantiate)
    {"I001", "recursive class structure"},
    {"I002", "cyclic parameter or structural dependency"},
    {"I003", "partial class instantiated or called"},
    {"I004", "outer without inner"},
    {"I005", "a base class of a kind MLS 7.1.3 does not allow"},
    {"I006", "equations or algorithms in a record, connector or type"},
    {"I007", "protected elements in a record or connector"},
    {"I008", "a prefix a record, connector or function component cannot have"},
    {"I009", "a package component that is not a constant"},
    {"I010", "an acausal variable in a public connector of a block"},
    {"I011", "a record or connector component of a class kind it cannot contain"},
    {"I012", "a function with more than one body or an initial algorithm"},
    {"I013", "an inner that is not a subtype of its outer"},
    {"I014", "an unbalanced connector"},
    // T: types and dimensions (instantiate, flatten, flat)
    {"T001", "array shape of a modification or subscript list"},
    {"T002", "a component of a package or function class"},
    {"T003", "invalid array dimension"},
    {"T004", "a structural value of the wrong type"},
    {"T005", "subscript out of bounds or too many subscripts"},
    {"T006", "a loop iterator subscripted"},
    {"T007", "a structural value depends on a non-parameter"},
    {"T008", "a class or structured component where a value is needed in evaluation"},
    {"T009", "a parameter or constant without value where one is needed"},
    {"T010", "a structural expression cannot be evaluated"},
    {"T011", "a component or class used as a value"},
    {"T012", "the sides of an equation have different sizes"},
    {"T013", "wrong record constructor"},
    {"T014", "a public function component that is neither input nor output"},
    {"T015", "a non-function class called"},
    {"T016", "wrong number of arguments"},
    {"T017", "der() of something that is not a variable expression"},
    {"T018", "a for range that is not an array"},
    {"T019", "if-equation branches with different equation counts, or no else"},
    {"T020", "type mismatch in an equation, binding, attribute or condition"},
    {"T021", "a function with an equation section"},
    {"T022", "a parameter or constant bound to an expression of higher variability"},
    {"T023", "operand types of an operator or if-expression"},
    {"T024", "when-equation branches assigning different variables"},
    {"T025", "an equation without any variable"},
    {"T026", "a built-in argument of the wrong type"},
    {"T027", "array operand sizes that do not fit the operator"},
    // C: connections (flatten)
    {"C001", "incompatible connectors or connector array sizes"},
    {"C002", "flow connected to potential"},
    {"C003", "two signal sources in one connection set"},
    {"C004", "connect() of a non-connector"},
    {"C005", "a connector connected to itself"},
    {"C006", "matched connector elements of different types"},
    {"C007", "a causal connector variable connected to an acausal one"},
    {"C008", "a connector component declared parameter or constant"},
    {"C009", "two connectors of outer elements connected"},
    // F: flattening (flatten)
    {"F010", "external object without constructor or destructor"},
    {"F011", "connect() inside a when-equation"},
    {"F012", "connect() inside an if-equation with a non-parameter condition"},
    {"F013", "nested when-equations"},
    {"F014", "a when-equation in an initial equation section"},
    {"F015", "reinit() outside a when-equation"},
    {"F016", "a model-only operator or a when-statement in a function"},
    {"F017", "an assignment to a function input, parameter or constant"},
    {"F018", "an equation in a when-equation that assigns no variable"},
    {"F019", "a return-statement outside a function"},
    {"F020", "a when-statement nested in another statement or in an initial algorithm"},
    {"F100", "internal: a loop iterator's value is needed, so the for-equation is unrolled (never shown)"},
    // A: alias elimination (alias)
    {"A001", "aliased variables with different fixed start values"},
    // S: structural analysis (structure)
    {"S001", "the flat model cannot be lowered to a scalar DAE"},
    {"S002", "index reduction must differentiate a function without a derivative annotation whose body cannot be differentiated either"},
    {"S010", "structurally singular: equations that determine the same unknown, or determine none"},
    {"S011", "structurally singular: unknowns that no equation determines"},
    {"S012", "index reduction failed"},
    {"S013", "an equation left without unknown after index reduction"},
    {"S020", "a stateSelect request that cannot be honoured"},
    {"S030", "an initial condition over-determines the initialization (a warning for a redundant fixed start value, which is left out and checked at run time)"},
    {"S031", "an initial condition uses a derivative the equations do not contain"},
    // U: outside the supported subset (all)
    {"U001", "outside the supported subset"},
    {"U002", "code generation does not support this yet (the model passes vmtc check)"},
    // D: driver (driver)
    {"D002", "the model named by -m is not found"},
    {"D003", "-m names a package, function or type"},
    {"D010", "vmtc check: model not balanced"},
    {"D020", "the model cache directory cannot be created"},
    {"D021", "internal: the C++ compiler rejected the generated model"},
    {"D022", "the executable cannot be written"},
    {"D023", "the generated model does not compile or link with the libraries of its external functions"},
    {"D024", "the model executable cannot be run"},
};

}  // namespace

std::span<const DiagnosticCode> diagnosticCodes() { return kCodes; }

const DiagnosticCode* findDiagnosticCode(std::string_view code) {
  const auto* found = std::find_if(std::begin(kCodes), std::end(kCodes), [&](const DiagnosticCode& entry) { return entry.code == code; });
  return found == std::end(kCodes) ? nullptr : found;
}

}  // namespace vmt
