// `hairshade eval`: JSON queries of the exact model and the convolution methods (DESIGN §5).
#pragma once
#include <iosfwd>
#include <string>

namespace hairshade {

enum class EvalFormat { Json, Table };

// Reads the request from `in`, writes the answer to `out`, progress to `err`. Throws InputError on
// bad input.
void run_eval(std::istream& in, std::ostream& out, std::ostream& err, EvalFormat format, int threads);

} // namespace hairshade
