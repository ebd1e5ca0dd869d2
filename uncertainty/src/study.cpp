#include "uncertainty/study.h"

#include "geom/sha256.h"

namespace crashfit::uncertainty {

StudyHeader study_header(const scenario::Scenario& s) {
  return {s.name, s.file, geom::sha256_hex(s.text), s.display, s.seed};
}

}  // namespace crashfit::uncertainty
