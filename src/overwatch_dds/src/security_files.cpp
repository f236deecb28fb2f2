#include "security_files.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <ctime>
#include <iomanip>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

namespace overwatch::dds::detail {

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
void FreeCerts(STACK_OF(X509)* certs) { sk_X509_free(certs); }  // sk_X509_free is a macro
using Certs = std::unique_ptr<STACK_OF(X509), Deleter<STACK_OF(X509), FreeCerts>>;

[[noreturn]] void Fail(const std::filesystem::path& file, const std::string& what) {
  ERR_clear_error();
  throw SecurityError(file.string() + ": " + what);
}

// OpenSSL's newest error, as text (empty when none).
std::string OpenSslReason() {
  const unsigned long code = ERR_peek_last_error();
  if (code == 0) return "";
  char text[256];
  ERR_error_string_n(code, text, sizeof(text));
  return std::string(" (") + text + ")";
}

Bio OpenFile(const std::filesystem::path& file) {
  Bio bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) Fail(file, "cannot be read");
  return bio;
}

Cert LoadCert(const std::filesystem::path& file, const char* what) {
  Bio bio = OpenFile(file);
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) Fail(file, std::string("not a PEM ") + what + OpenSslReason());
  return cert;
}

Store StoreOf(const X509* ca) {
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), const_cast<X509*>(ca));
  return store;
}

void CheckIdentity(const SecurityOptions& s) {
  const Cert ca = LoadCert(s.identity_ca, "certificate (identity CA)");
  const Cert cert = LoadCert(s.certificate, "certificate");
  const Store store = StoreOf(ca.get());
  const StoreCtx ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
  if (X509_verify_cert(ctx.get()) != 1) {
    Fail(s.certificate, std::string(X509_verify_cert_error_string(
                            X509_STORE_CTX_get_error(ctx.get()))) +
                            " (identity CA " + s.identity_ca.string() + ")");
  }
  Bio bio = OpenFile(s.private_key);
  const Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) Fail(s.private_key, "not a PEM private key (or it needs a password)" + OpenSslReason());
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    Fail(s.private_key, "is not the key of " + s.certificate.string());
  }
}

// The signed text of an S/MIME document verified against the permissions CA.
std::string VerifiedText(const std::filesystem::path& file, const X509* ca) {
  Bio in = OpenFile(file);
  BIO* content = nullptr;
  const Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  const Bio content_owner(content);
  if (!p7) Fail(file, "not an S/MIME document" + OpenSslReason());
  // The signer must be the permissions CA itself (NOINTERN: no certificate carried in the
  // document counts); its key usage is not checked (NOVERIFY), as the vendors do not either.
  const Certs signers(sk_X509_new_null());
  sk_X509_push(signers.get(), const_cast<X509*>(ca));
  const Store store(X509_STORE_new());
  const Bio out(BIO_new(BIO_s_mem()));
  const int flags = PKCS7_TEXT | PKCS7_NOINTERN | PKCS7_NOVERIFY;
  if (PKCS7_verify(p7.get(), signers.get(), store.get(), content, out.get(), flags) != 1) {
    Fail(file, "signature does not verify against the permissions CA" + OpenSslReason());
  }
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

// "YYYY-MM-DDTHH:MM:SS" (UTC; a zone suffix is not interpreted) -> seconds since the epoch.
std::time_t ParseUtc(const std::string& text) {
  std::tm tm{};
  std::istringstream in(text);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  return in.fail() ? -1 : timegm(&tm);
}

void CheckValidity(const std::filesystem::path& file, const std::string& text) {
  std::smatch before, after;
  static const std::regex kBefore("<not_before>\\s*([^<\\s]+)\\s*</not_before>");
  static const std::regex kAfter("<not_after>\\s*([^<\\s]+)\\s*</not_after>");
  if (!std::regex_search(text, before, kBefore) || !std::regex_search(text, after, kAfter)) {
    Fail(file, "no <validity> with <not_before> and <not_after>");
  }
  const std::time_t now = std::time(nullptr);
  const std::time_t from = ParseUtc(before[1]), until = ParseUtc(after[1]);
  if (from < 0 || until < 0) Fail(file, "validity dates are not YYYY-MM-DDTHH:MM:SS");
  if (now < from) Fail(file, "not valid before " + before[1].str() + " UTC");
  if (now > until) Fail(file, "expired: valid until " + after[1].str() + " UTC");
}

}  // namespace

void CheckSecurityFileContents(const SecurityOptions& s) {
  CheckIdentity(s);
  const Cert permissions_ca = LoadCert(s.permissions_ca, "certificate (permissions CA)");
  VerifiedText(s.governance, permissions_ca.get());
  CheckValidity(s.permissions, VerifiedText(s.permissions, permissions_ca.get()));
}

}  // namespace overwatch::dds::detail
