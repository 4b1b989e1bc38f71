// The service's view of a request (serve/http.h) from one Boost.Beast has read: for the server and
// for parseHttpRequest, so that both look at the same parts.
#pragma once

#include <boost/beast/http.hpp>

#include "serve/http.h"

namespace kouxing::serve {

// The parts decide() looks at (without the body: `withBody` copies it too).
HttpRequest requestOf(const boost::beast::http::request<boost::beast::http::string_body>& message, bool withBody);

}  // namespace kouxing::serve
