// The download menu's ".ipynb" entry (book/_ext/curvlib_book.py) is a link to
// a relative file. The theme opens menu links in a new tab; for a notebook a
// download is wanted, also from file://: add the download attribute.
(function () {
  "use strict";
  function fix() {
    document.querySelectorAll("a.btn-download-ipynb-button").forEach(function (a) {
      var name = decodeURIComponent(a.getAttribute("href").split("/").pop());
      a.setAttribute("download", name);
      a.removeAttribute("target");
    });
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", fix);
  else fix();
})();
