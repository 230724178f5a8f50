// The download menu's ".ipynb" entry (book/_ext/curvlib_book.py) links to the
// page's notebook, a file beside the HTML. A page opened from file:// may not
// download that file (the browser treats it as another origin), so the page
// also carries the notebook (script#curvlib-notebook) and the link hands it
// over as a same-origin blob with a download name; over http the file is used.
(function () {
  "use strict";
  function fix() {
    var data = document.getElementById("curvlib-notebook");
    document.querySelectorAll("a.btn-download-ipynb-button").forEach(function (a) {
      var name = (data && data.getAttribute("data-name")) || decodeURIComponent(a.getAttribute("href").split("/").pop());
      a.setAttribute("download", name);
      a.removeAttribute("target");
      if (!data || location.protocol !== "file:") return;
      a.addEventListener("click", function (e) {
        e.preventDefault();
        var url = URL.createObjectURL(new Blob([data.textContent], {type: "application/x-ipynb+json"}));
        var tmp = document.createElement("a");
        tmp.href = url; tmp.download = name; document.body.appendChild(tmp); tmp.click(); tmp.remove();
        setTimeout(function () { URL.revokeObjectURL(url); }, 10000);
      });
    });
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", fix);
  else fix();
})();
