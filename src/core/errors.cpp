#include "ttql/core/errors.hpp"

#include <new>

namespace ttql {

int report_current_exception(std::ostream& err, const std::string& program, const std::string& input) {
  try {
    throw;
  } catch (const InputError& e) {
    err << program << ": " << (input.empty() ? "" : excerpt(input) + ": ") << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    err << program << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PreconditionError& e) {
    err << program << ": internal error, a broken precondition (a bug, please report): " << e.what() << "\n";
    return kExitInternal;
  } catch (const std::invalid_argument& e) {  // option values rejected by the parsers
    err << program << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ConsistencyError& e) {
    err << program << ": INTERNAL INCONSISTENCY (a bug, please report): " << e.what() << "\n";
    return kExitInternal;
  } catch (const std::bad_alloc&) {
    err << program << ": out of memory\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << program << ": internal error (a bug, please report): " << e.what() << "\n";
    return kExitInternal;
  } catch (...) {
    err << program << ": internal error (a bug, please report): unknown exception\n";
    return kExitInternal;
  }
}

}  // namespace ttql
