#pragma once
// Fast DDS return codes, converted to text in this one place (STYLE.md "Errors", after realdds).
// DDS set-up failures throw DdsError, caught once in main like the other set-up errors.
#include <fastrtps/types/TypesBase.h>

#include <stdexcept>
#include <string_view>

namespace fleetmap::dds {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// A DDS entity could not be created or an operation failed; what() names the operation and,
// where there is one, the return code.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The code's name as in the DDS specification, e.g. "RETCODE_PRECONDITION_NOT_MET".
const char* ReturnCodeName(const ReturnCode& code);

// Throws DdsError "<operation>: <name>" unless code is RETCODE_OK.
void ThrowIfFailed(const ReturnCode& code, std::string_view operation);

}  // namespace fleetmap::dds
