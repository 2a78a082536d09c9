# wmr_refuse_placeholder(VARIABLE VALUE): stops the configure run when VALUE (an address or
# a "Name <mail>") names a host reserved for examples (RFC 2606 and RFC 6761: example.org,
# example.com, example.net, *.example, *.invalid, *.test, localhost): a package must not
# tell people to write to or browse an address that nobody serves (docs/packaging.md).
# scripts/package.sh makes the same check before it builds anything.
function(wmr_refuse_placeholder variable value)
  string(TOLOWER "${value}" v)
  # A test package (CI's: WMR_PACKAGE_FOR_TESTS=1 in the environment, never published) may
  # name a mail host under .test, the name RFC 6761 keeps for testing (scripts/package-values.sh).
  if("$ENV{WMR_PACKAGE_FOR_TESTS}" STREQUAL "1" AND v MATCHES "^[^<>]+ <[^<>@ ]+@[a-z0-9.-]+\\.test>$")
    return()
  endif()
  if(v MATCHES "(^|[@./])(example\\.(org|com|net)|[a-z0-9-]+\\.(example|invalid|test)|localhost)([/:>]|$)")
    message(FATAL_ERROR
      "${variable}='${value}' is a placeholder (a host reserved for examples): set it to the "
      "project's real value, e.g. -D${variable}=..., or leave it empty where that is allowed "
      "(docs/packaging.md)")
  endif()
endfunction()
