#include "codec_binding.h"

#include <string>

namespace activedoor::devices::detail {

can::Expected<const can::Message*> BindMessage(const can::Database& db,
                                               const can::MessageLayout& layout) {
  const can::Message* message = db.FindMessage(layout.name);
  if (message == nullptr) {
    return can::Error{db.file() + ": no message '" + layout.name + "' in the signal database"};
  }
  if (can::Status s = can::CheckLayout(*message, layout); !s) return can::Error{s.message()};
  return message;
}

can::Expected<const can::Message*> BindProtectedMessage(const can::Database& db,
                                                        const can::MessageLayout& layout) {
  auto message = BindMessage(db, layout);
  if (!message) return message;
  if (!(*message)->e2e_data_id) {
    return can::Error{can::Where(**message) + ": message " + layout.name +
                      " is not E2E-protected (no E2EDataId)"};
  }
  if (auto s = can::ValidateE2eLayout(**message); !s) return can::Error{s.message()};
  return message;
}

}  // namespace activedoor::devices::detail
