#pragma once
// MUSCO_VERIFY_API marks what libmusco_verify.so exports. The library is built with hidden
// visibility and every static archive's symbols hidden (platform.md trap 2: SUNDIALS must not
// be visible to, or bind to, libSimTKmath's bundled copy), so anything a caller uses that is
// not inline must carry this mark.
#define MUSCO_VERIFY_API __attribute__((visibility("default")))
