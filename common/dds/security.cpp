#include "dds/security.h"

#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <tinyxml2.h>

namespace servo::dds {

namespace {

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

// OpenSSL's own reason for the last failure, and its error queue cleared.
std::string openssl_reason() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "no OpenSSL detail";
  char text[256];
  ERR_error_string_n(code, text, sizeof text);
  return text;
}

Bio open_file(const std::string& file) {
  if (file.empty()) throw SecurityError(file, "no file named");
  if (!std::ifstream(file).good()) {
    throw SecurityError(file, std::string("cannot be read: ") + std::strerror(errno));
  }
  Bio bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) throw SecurityError(file, "cannot be opened: " + openssl_reason());
  return bio;
}

std::string time_text(const ASN1_TIME* time) {
  Bio out(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(out.get(), time);
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

X509Ptr load_certificate(const std::string& file) {
  Bio bio = open_file(file);
  X509Ptr certificate(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!certificate) {
    throw SecurityError(file, "not a PEM X.509 certificate: " + openssl_reason());
  }
  if (X509_cmp_current_time(X509_get0_notBefore(certificate.get())) >= 0) {
    throw SecurityError(
        file, "certificate not valid before " + time_text(X509_get0_notBefore(certificate.get())));
  }
  if (X509_cmp_current_time(X509_get0_notAfter(certificate.get())) <= 0) {
    throw SecurityError(
        file, "certificate expired on " + time_text(X509_get0_notAfter(certificate.get())));
  }
  return certificate;
}

StorePtr trusting(X509* ca) {
  StorePtr store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca) != 1) {
    throw SecurityError("", "OpenSSL store: " + openssl_reason());
  }
  return store;
}

void verify_issued_by(X509* certificate, X509* ca, const std::string& file,
                      const std::string& ca_file) {
  StorePtr store = trusting(ca);
  StoreCtxPtr context(X509_STORE_CTX_new());
  if (!context || X509_STORE_CTX_init(context.get(), store.get(), certificate, nullptr) != 1) {
    throw SecurityError(file, "OpenSSL verification context: " + openssl_reason());
  }
  if (X509_verify_cert(context.get()) != 1) {
    throw SecurityError(file,
                        std::string("not a valid certificate of the CA in ") + ca_file + ": " +
                            X509_verify_cert_error_string(X509_STORE_CTX_get_error(context.get())));
  }
}

// The subject in the certificate's order, e.g. "O=Servo,CN=rig", as Fast DDS
// compares it with a grant's subject_name.
std::string subject_text(X509* certificate) {
  Bio out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(certificate), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

// The content of an S/MIME document signed by ca, or SecurityError.
std::string verified_content(const std::string& file, X509* ca, const std::string& ca_file) {
  Bio bio = open_file(file);
  BIO* detached = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(bio.get(), &detached));
  Bio content(detached);
  if (!p7) throw SecurityError(file, "not an S/MIME signed document: " + openssl_reason());
  StorePtr store = trusting(ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    throw SecurityError(file, "signature does not verify against the permissions CA in " + ca_file +
                                  ": " + openssl_reason());
  }
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

// A distinguished name as its attribute=value parts, spaces ignored, in
// order: Fast DDS matches a grant only in the certificate's order
// ("O=Servo, CN=rig" matches, "CN=rig,O=Servo" does not).
std::vector<std::string> name_parts(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : text + ",") {
    if (c == ',') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
    } else if (c != ' ' && c != '\n' && c != '\t') {
      part.push_back(c);
    }
  }
  return parts;
}

void check_grant_subject(const std::string& file, const std::string& content,
                         const std::string& subject, const std::string& certificate_file) {
  tinyxml2::XMLDocument document;
  if (document.Parse(content.c_str(), content.size()) != tinyxml2::XML_SUCCESS) {
    throw SecurityError(file, std::string("signed content is not XML: ") + document.ErrorStr());
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  const auto* permissions = root ? root->FirstChildElement("permissions") : nullptr;
  if (permissions == nullptr) throw SecurityError(file, "no <permissions> element");
  for (auto* grant = permissions->FirstChildElement("grant"); grant != nullptr;
       grant = grant->NextSiblingElement("grant")) {
    const auto* name = grant->FirstChildElement("subject_name");
    if (name != nullptr && name->GetText() != nullptr &&
        name_parts(name->GetText()) == name_parts(subject)) {
      return;
    }
  }
  throw SecurityError(file, "no grant for subject '" + subject + "' of " + certificate_file);
}

}  // namespace

void verify_security_files(const SecurityFiles& files) {
  ERR_clear_error();
  const X509Ptr identity_ca = load_certificate(files.identity_ca);
  const X509Ptr certificate = load_certificate(files.identity_certificate);
  verify_issued_by(certificate.get(), identity_ca.get(), files.identity_certificate,
                   files.identity_ca);
  {
    Bio bio = open_file(files.private_key);
    KeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key) throw SecurityError(files.private_key, "not a PEM private key: " + openssl_reason());
    if (X509_check_private_key(certificate.get(), key.get()) != 1) {
      ERR_clear_error();
      throw SecurityError(files.private_key,
                          "does not match the certificate " + files.identity_certificate);
    }
  }
  const X509Ptr permissions_ca = load_certificate(files.permissions_ca);
  const std::string governance =
      verified_content(files.governance, permissions_ca.get(), files.permissions_ca);
  if (governance.find("<domain_access_rules>") == std::string::npos) {
    throw SecurityError(files.governance, "no <domain_access_rules> (not a governance document)");
  }
  const std::string permissions =
      verified_content(files.permissions, permissions_ca.get(), files.permissions_ca);
  check_grant_subject(files.permissions, permissions, subject_text(certificate.get()),
                      files.identity_certificate);
}

void apply_security(const SecurityFiles& files, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& properties = qos.properties().properties();
  const auto set = [&](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + files.identity_ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + files.identity_certificate);
  set("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + files.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + files.permissions_ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", "file://" + files.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + files.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace servo::dds
