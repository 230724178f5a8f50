// ipywidgets' HTML manager typesets widget labels with the MathJax 2 API
// (MathJax.Hub.Queue); the book loads MathJax 3. This shim gives MathJax 3 the
// one MathJax 2 call the widgets make, so labels such as "θ" render instead of
// raising an error. Loaded after the MathJax configuration, before MathJax runs.
(function () {
  "use strict";
  var pending = [];
  function flush() {
    var mj = window.MathJax;
    if (!mj || typeof mj.typesetPromise !== "function") return false;
    var els = pending.splice(0);
    if (els.length) mj.typesetPromise(els).catch(function () {});
    return true;
  }
  var hub = {
    Queue: function () {
      for (var i = 0; i < arguments.length; i++) {
        var job = arguments[i];
        if (Array.isArray(job) && job[0] === "Typeset" && job[2]) pending.push(job[2]);
      }
      if (!flush()) {
        var tries = 0, timer = setInterval(function () { if (flush() || ++tries > 400) clearInterval(timer); }, 50);
      }
    }
  };
  function install() { if (window.MathJax && !window.MathJax.Hub) window.MathJax.Hub = hub; }
  install();
  document.addEventListener("DOMContentLoaded", install);
  window.addEventListener("load", function () { install(); flush(); });
})();
