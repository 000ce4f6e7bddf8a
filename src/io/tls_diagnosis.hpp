#pragma once
// Why a TLS connection to the broker fails, in words an operator can act on.
//
// Paho reports every TLS failure as "TCP/TLS connect failure" (its OpenSSL
// error callback cannot be used safely with Paho C++ 1.2: it keeps a pointer
// to a destroyed options object). So after such a failure the link runs this
// check once: its own handshake with the same CA, client certificate and host
// name, reporting which step fails ("not trusted by ca_file ...", "does not
// name host ...", "handshake failed: ...").
//
// Blocking (bounded by `timeout`); call it off the control thread.

#include <chrono>
#include <string>

namespace fg {

struct TlsCheck {
    std::string host;
    int port = 0;
    std::string ca_file;    ///< empty: the system's trust store
    std::string cert_file;  ///< optional client certificate
    std::string key_file;   ///< empty: inside cert_file
    bool verify_hostname = true;
};

/// Empty when every check passes (then the broker refused us for another reason).
std::string diagnose_tls(const TlsCheck& check, std::chrono::milliseconds timeout);

/// Host and port of "ssl://host:port" (brackets around IPv6 removed); false if unparsable.
bool split_host_port(const std::string& uri, std::string& host, int& port);

}  // namespace fg
