#include "vamir/atomic_file.h"

#include "vamir/output_transaction.h"

namespace vamir {

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  OutputTransaction transaction;
  transaction.write(path, write);
  transaction.commit();
}

}  // namespace vamir
