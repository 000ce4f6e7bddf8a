#include "io/tls_diagnosis.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <openssl/err.h>
#include <openssl/ssl.h>
#include <openssl/x509v3.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <memory>

#include "io/unique_fd.hpp"

namespace fg {

namespace {

struct SslCtxFree {
    void operator()(SSL_CTX* c) const { SSL_CTX_free(c); }
};
struct SslFree {
    void operator()(SSL* s) const { SSL_free(s); }
};
struct X509Free {
    void operator()(X509* x) const { X509_free(x); }
};
struct AddrFree {
    void operator()(addrinfo* a) const { freeaddrinfo(a); }
};
std::string openssl_error() {
    const unsigned long e = ERR_get_error();
    ERR_clear_error();
    if (e == 0) return "no OpenSSL detail";
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    return buf;
}

// A blocking TCP connection with send/receive timeouts (they bound connect too).
UniqueFd connect_tcp(const std::string& host, int port, std::chrono::milliseconds timeout,
                     std::string& error) {
    addrinfo hints{};
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* raw = nullptr;
    if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &raw) != 0) {
        error = "cannot resolve host '" + host + "'";
        return UniqueFd();
    }
    std::unique_ptr<addrinfo, AddrFree> res(raw);
    UniqueFd fd(::socket(res->ai_family, SOCK_STREAM | SOCK_CLOEXEC, 0));
    if (!fd.valid()) return fd;
    timeval tv{static_cast<time_t>(timeout.count() / 1000),
               static_cast<suseconds_t>((timeout.count() % 1000) * 1000)};
    ::setsockopt(fd.get(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    ::setsockopt(fd.get(), SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    if (::connect(fd.get(), res->ai_addr, res->ai_addrlen) != 0) {
        error = "cannot reach " + host + ":" + std::to_string(port);
        return UniqueFd();
    }
    return fd;
}

std::string load_files(SSL_CTX* ctx, const TlsCheck& c) {
    if (!c.ca_file.empty()) {
        if (SSL_CTX_load_verify_locations(ctx, c.ca_file.c_str(), nullptr) != 1)
            return "ca_file '" + c.ca_file + "' cannot be loaded: " + openssl_error();
    } else if (SSL_CTX_set_default_verify_paths(ctx) != 1) {
        return "the system trust store cannot be loaded: " + openssl_error();
    }
    if (c.cert_file.empty()) return {};
    if (SSL_CTX_use_certificate_chain_file(ctx, c.cert_file.c_str()) != 1)
        return "cert_file '" + c.cert_file + "' cannot be loaded: " + openssl_error();
    const std::string& key = c.key_file.empty() ? c.cert_file : c.key_file;
    if (SSL_CTX_use_PrivateKey_file(ctx, key.c_str(), SSL_FILETYPE_PEM) != 1)
        return "key_file '" + key + "' cannot be loaded or does not match: " + openssl_error();
    return {};
}

std::string check_peer(SSL* ssl, const TlsCheck& c) {
    const long verify = SSL_get_verify_result(ssl);
    if (verify != X509_V_OK) {
        return "the broker's certificate is not trusted by " +
               (c.ca_file.empty() ? std::string("the system trust store")
                                  : "ca_file '" + c.ca_file + "'") +
               ": " + X509_verify_cert_error_string(verify);
    }
    if (!c.verify_hostname) return {};
    std::unique_ptr<X509, X509Free> peer(SSL_get1_peer_certificate(ssl));
    if (!peer) return "the broker sent no certificate";
    in6_addr any{};
    const bool is_ip = inet_pton(AF_INET, c.host.c_str(), &any) == 1 ||
                       inet_pton(AF_INET6, c.host.c_str(), &any) == 1;
    const int ok = is_ip ? X509_check_ip_asc(peer.get(), c.host.c_str(), 0)
                         : X509_check_host(peer.get(), c.host.c_str(), c.host.size(), 0, nullptr);
    if (ok != 1) {
        return "the broker's certificate does not name host '" + c.host +
               "' (hostname verification is on: use a name the certificate carries, or set "
               "[mqtt] verify_hostname = false)";
    }
    return {};
}

}  // namespace

std::string diagnose_tls(const TlsCheck& c, std::chrono::milliseconds timeout) {
    std::unique_ptr<SSL_CTX, SslCtxFree> ctx(SSL_CTX_new(TLS_client_method()));
    if (!ctx) return "OpenSSL: " + openssl_error();
    if (auto err = load_files(ctx.get(), c); !err.empty()) return err;
    std::string error;
    const UniqueFd fd = connect_tcp(c.host, c.port, timeout, error);
    if (!fd.valid()) return error;
    std::unique_ptr<SSL, SslFree> ssl(SSL_new(ctx.get()));
    SSL_set_fd(ssl.get(), fd.get());
    SSL_set_tlsext_host_name(ssl.get(), c.host.c_str());
    SSL_set_verify(ssl.get(), SSL_VERIFY_NONE, nullptr);  // finish, then judge the result
    if (SSL_connect(ssl.get()) != 1) return "TLS handshake failed: " + openssl_error();
    std::string verdict = check_peer(ssl.get(), c);
    SSL_shutdown(ssl.get());
    return verdict;
}

bool split_host_port(const std::string& uri, std::string& host, int& port) {
    const auto scheme = uri.find("://");
    if (scheme == std::string::npos) return false;
    std::string rest = uri.substr(scheme + 3);
    rest = rest.substr(0, rest.find('/'));
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos) return false;
    host = rest.substr(0, colon);
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']')
        host = host.substr(1, host.size() - 2);
    try {
        port = std::stoi(rest.substr(colon + 1));
    } catch (const std::exception&) {
        return false;
    }
    return !host.empty() && port > 0 && port < 65536;
}

}  // namespace fg
