#include "skate/transport/security.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace skate::transport {

namespace {

namespace fs = std::filesystem;

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

[[noreturn]] void Fail(const std::string& file, const std::string& what) {
  // OpenSSL's own reason, when it has one, helps tell a bad signature from a parse error.
  std::string reason;
  if (const unsigned long e = ERR_get_error(); e != 0) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof(buf));
    reason = " (" + std::string(buf) + ")";
  }
  ERR_clear_error();
  throw std::runtime_error("DDS security: " + file + ": " + what + reason);
}

Bio OpenFile(const std::string& file) {
  if (!fs::is_regular_file(file)) Fail(file, "no such file (make one with `skate security init`)");
  Bio bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) Fail(file, "cannot open");
  return bio;
}

X509Ptr ReadCert(const std::string& file) {
  Bio bio = OpenFile(file);
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) Fail(file, "not a PEM certificate");
  return cert;
}

StorePtr StoreOf(const std::string& ca_file) {
  X509Ptr ca = ReadCert(ca_file);
  StorePtr store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca.get()) != 1) Fail(ca_file, "cannot use as CA");
  return store;
}

// A signed XML document as Fast DDS reads it: S/MIME, text mode, signed by the permissions CA.
void VerifySigned(const std::string& file, const std::string& ca_file, const char* what) {
  StorePtr store = StoreOf(ca_file);
  Bio bio = OpenFile(file);
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(bio.get(), &content));
  Bio content_owner(content);
  if (!p7) Fail(file, std::string("not an S/MIME signed ") + what + " document");
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    Fail(file, std::string("the signature of this ") + what +
                   " document does not verify against the permissions CA " + ca_file +
                   ": it was modified after signing, or signed by another CA");
  }
}

}  // namespace

SecurityFiles SecurityFilesIn(const std::string& dir, const std::string& identity) {
  SecurityFiles f;
  if (dir.empty()) return f;
  const fs::path root = fs::absolute(dir).lexically_normal();
  const fs::path id = root / identity;
  f.identity_ca = (root / "ca" / "ca.pem").string();
  f.permissions_ca = f.identity_ca;
  f.governance = (root / "governance.p7s").string();
  f.identity_certificate = (id / "cert.pem").string();
  f.private_key = (id / "key.pem").string();
  f.permissions = (id / "permissions.p7s").string();
  return f;
}

std::string ResolveSecurityDir(const std::string& option) {
  if (!option.empty()) return option;
  const char* env = std::getenv(kSecurityEnvVar);
  return env == nullptr ? std::string{} : std::string(env);
}

void CheckSecurityFiles(const SecurityFiles& f) {
  X509Ptr cert = ReadCert(f.identity_certificate);
  {
    StorePtr store = StoreOf(f.identity_ca);
    StoreCtxPtr ctx(X509_STORE_CTX_new());
    if (!ctx || X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr) != 1) {
      Fail(f.identity_certificate, "cannot set up certificate verification");
    }
    if (X509_verify_cert(ctx.get()) != 1) {
      Fail(f.identity_certificate,
           std::string("does not verify against the identity CA ") + f.identity_ca + ": " +
               X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())));
    }
  }
  {
    Bio bio = OpenFile(f.private_key);
    KeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key) Fail(f.private_key, "not an unencrypted PEM private key");
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      Fail(f.private_key, "does not belong to the certificate " + f.identity_certificate);
    }
  }
  VerifySigned(f.governance, f.permissions_ca, "governance");
  VerifySigned(f.permissions, f.permissions_ca, "permissions");
}

}  // namespace skate::transport
