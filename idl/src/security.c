/* DDS Security for a Cyclone participant: the credentials of a --secure
 * directory checked with OpenSSL (so that a bad file is named, which the
 * plugins do not do), then handed to Cyclone's builtin plugins as the
 * standard dds.sec.* participant QoS properties. */
/* realpath: XSI (the tree builds strict C11 + POSIX.1-2008). */
#define _XOPEN_SOURCE 700
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include "trishake/wire.h"

static const char *const file_names[TSW_SEC_NFILES] = {
    [TSW_SEC_IDENTITY_CA] = "identity_ca.pem",   [TSW_SEC_CERT] = "cert.pem",
    [TSW_SEC_KEY] = "key.pem",                   [TSW_SEC_PERMISSIONS_CA] = "permissions_ca.pem",
    [TSW_SEC_GOVERNANCE] = "governance.p7s",     [TSW_SEC_PERMISSIONS] = "permissions.p7s",
};

static void path_of(const char *dir, tsw_sec_file f, char *out, size_t size) {
  size_t n = strlen(dir);
  snprintf(out, size, "%s%s%s", dir, n && dir[n - 1] == '/' ? "" : "/", file_names[f]);
}

/* OpenSSL's reason for the last failure, or `fallback`. */
static const char *ssl_reason(const char *fallback) {
  unsigned long e = ERR_peek_last_error();
  const char *r = e ? ERR_reason_error_string(e) : NULL;
  ERR_clear_error();
  return r ? r : fallback;
}

#define FAIL(...)                                                                                 \
  do {                                                                                            \
    snprintf(err, err_size, __VA_ARGS__);                                                         \
    goto out;                                                                                     \
  } while (0)

static X509 *read_cert(const char *path) {
  FILE *f = fopen(path, "r");
  X509 *c = f ? PEM_read_X509(f, NULL, NULL, NULL) : NULL;
  if (f)
    fclose(f);
  return c;
}

static X509_STORE *store_of(X509 *ca) {
  X509_STORE *s = X509_STORE_new();
  if (s && X509_STORE_add_cert(s, ca) != 1) {
    X509_STORE_free(s);
    return NULL;
  }
  return s;
}

/* Checks an S/MIME document's signature against the permissions CA. */
static int check_signed(const char *path, X509_STORE *pca, char *err, size_t err_size) {
  int rc = -1;
  BIO *in = BIO_new_file(path, "r"), *content = NULL, *sink = BIO_new(BIO_s_null());
  PKCS7 *p7 = in ? SMIME_read_PKCS7(in, &content) : NULL;
  if (!p7)
    FAIL("%s: not an S/MIME signed document (%s)", path, ssl_reason("unreadable"));
  if (PKCS7_verify(p7, NULL, pca, content, sink, PKCS7_TEXT) != 1)
    FAIL("%s: not signed by the permissions CA (%s)", path, ssl_reason("bad signature"));
  rc = 0;
out:
  PKCS7_free(p7);
  BIO_free(content);
  BIO_free(in);
  BIO_free(sink);
  return rc;
}

int tsw_security_check(const char *dir, char *err, size_t err_size) {
  char path[TSW_SEC_NFILES][1024];
  for (int f = 0; f < TSW_SEC_NFILES; f++) {
    path_of(dir, (tsw_sec_file)f, path[f], sizeof path[f]);
    FILE *fp = fopen(path[f], "r");
    if (!fp) {
      snprintf(err, err_size, "%s: %s", path[f], strerror(errno));
      return -1;
    }
    fclose(fp);
  }
  int rc = -1;
  X509 *ica = NULL, *pca = NULL, *cert = NULL;
  X509_STORE *istore = NULL, *pstore = NULL;
  X509_STORE_CTX *ctx = NULL;
  EVP_PKEY *key = NULL;
  if (!(ica = read_cert(path[TSW_SEC_IDENTITY_CA])))
    FAIL("%s: not a PEM certificate", path[TSW_SEC_IDENTITY_CA]);
  if (!(pca = read_cert(path[TSW_SEC_PERMISSIONS_CA])))
    FAIL("%s: not a PEM certificate", path[TSW_SEC_PERMISSIONS_CA]);
  if (!(cert = read_cert(path[TSW_SEC_CERT])))
    FAIL("%s: not a PEM certificate", path[TSW_SEC_CERT]);
  FILE *fk = fopen(path[TSW_SEC_KEY], "r");
  key = fk ? PEM_read_PrivateKey(fk, NULL, NULL, NULL) : NULL;
  if (fk)
    fclose(fk);
  if (!key)
    FAIL("%s: not an unencrypted PEM private key", path[TSW_SEC_KEY]);
  if (X509_check_private_key(cert, key) != 1)
    FAIL("%s: is not the key of %s", path[TSW_SEC_KEY], path[TSW_SEC_CERT]);
  if (!(istore = store_of(ica)) || !(pstore = store_of(pca)) || !(ctx = X509_STORE_CTX_new()))
    FAIL("out of memory checking %s", dir);
  if (X509_STORE_CTX_init(ctx, istore, cert, NULL) != 1 || X509_verify_cert(ctx) != 1)
    FAIL("%s: rejected by the identity CA %s: %s", path[TSW_SEC_CERT],
         path[TSW_SEC_IDENTITY_CA], X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx)));
  if (check_signed(path[TSW_SEC_GOVERNANCE], pstore, err, err_size) < 0 ||
      check_signed(path[TSW_SEC_PERMISSIONS], pstore, err, err_size) < 0)
    goto out;
  rc = 0;
out:
  ERR_clear_error();
  X509_STORE_CTX_free(ctx);
  X509_STORE_free(istore);
  X509_STORE_free(pstore);
  X509_free(ica);
  X509_free(pca);
  X509_free(cert);
  EVP_PKEY_free(key);
  return rc;
}

/* The plugins Cyclone ships (found by CMake: Debian keeps them outside the
 * loader's path, so they are named by full path). */
static const struct {
  const char *path_prop, *init_prop, *fini_prop, *lib, *init, *fini;
} plugins[] = {
    {"dds.sec.auth.library.path", "dds.sec.auth.library.init", "dds.sec.auth.library.finalize",
     TSW_SEC_AUTH_LIB, "init_authentication", "finalize_authentication"},
    {"dds.sec.access.library.path", "dds.sec.access.library.init",
     "dds.sec.access.library.finalize", TSW_SEC_AC_LIB, "init_access_control",
     "finalize_access_control"},
    {"dds.sec.crypto.library.path", "dds.sec.crypto.library.init",
     "dds.sec.crypto.library.finalize", TSW_SEC_CRYPTO_LIB, "init_crypto", "finalize_crypto"},
};

static const char *const file_props[TSW_SEC_NFILES] = {
    [TSW_SEC_IDENTITY_CA] = "dds.sec.auth.identity_ca",
    [TSW_SEC_CERT] = "dds.sec.auth.identity_certificate",
    [TSW_SEC_KEY] = "dds.sec.auth.private_key",
    [TSW_SEC_PERMISSIONS_CA] = "dds.sec.access.permissions_ca",
    [TSW_SEC_GOVERNANCE] = "dds.sec.access.governance",
    [TSW_SEC_PERMISSIONS] = "dds.sec.access.permissions",
};

static dds_qos_t *participant_qos(const char *dir, char *err, size_t err_size) {
  if (!dir || !dir[0])
    return dds_create_qos();
  if (tsw_security_check(dir, err, err_size) < 0) {
    char why[1200];
    snprintf(why, sizeof why, "%s", err);
    snprintf(err, err_size, "--secure: %s", why);
    return NULL;
  }
  char abs[PATH_MAX];
  if (!realpath(dir, abs)) {
    snprintf(err, err_size, "%s: %s", dir, strerror(errno));
    return NULL;
  }
  dds_qos_t *q = dds_create_qos();
  for (size_t i = 0; i < sizeof plugins / sizeof plugins[0]; i++) {
    dds_qset_prop(q, plugins[i].path_prop, plugins[i].lib);
    dds_qset_prop(q, plugins[i].init_prop, plugins[i].init);
    dds_qset_prop(q, plugins[i].fini_prop, plugins[i].fini);
  }
  for (int f = 0; f < TSW_SEC_NFILES; f++) {
    char uri[PATH_MAX + 16];
    snprintf(uri, sizeof uri, "file:%s/%s", abs, file_names[f]);
    dds_qset_prop(q, file_props[f], uri);
  }
  return q;
}

dds_entity_t tsw_participant_create(uint32_t domain, const char *secure_dir, char *err,
                                    size_t err_size) {
  dds_qos_t *q = participant_qos(secure_dir, err, err_size);
  if (!q)
    return DDS_RETCODE_BAD_PARAMETER;
  dds_entity_t pp = dds_create_participant(domain, q, NULL);
  dds_delete_qos(q);
  if (pp < 0 && secure_dir && secure_dir[0])
    snprintf(err, err_size,
             "--secure %s: the DDS Security plugins refused these credentials (%s): does "
             "permissions.p7s grant this certificate's subject on domain %u?",
             secure_dir, dds_strretcode(pp), (unsigned)domain);
  else if (pp < 0)
    snprintf(err, err_size, "creating the DDS participant: %s", dds_strretcode(pp));
  return pp;
}
